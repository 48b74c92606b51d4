#!/usr/bin/env bash
# Instruction profile (callgrind, deterministic on a shared machine) of one whole `fdyn run`
# (default: tiltrotor case 5), split into start-up, the run loop, the rotors, the airframe and the
# output files, with the rotor's element evaluations per simulated second and instructions per
# element. Needs valgrind. Usage: bench/profile_case.sh [SCENARIO] [OUTPUT_FILE]
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
scen=${1:-$repo/data/scenarios/tiltrotor_case5_hover_climb.yaml}
out_file=${2:-}
fdyn=$repo/${BUILD_DIR:-build}/fdyn
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
valgrind --tool=callgrind --callgrind-out-file="$work/cg.out" "$fdyn" run -q "$scen" -o "$work/run" >/dev/null 2>&1
callgrind_annotate --inclusive=yes "$work/cg.out" >"$work/incl.txt" 2>/dev/null
python3 - "$work/incl.txt" "$work/run/summary.json" "$scen" "$(git -C "$repo" rev-parse --short HEAD)" <<'EOF' | tee "${out_file:-/dev/null}"
import json, re, sys
incl, summ, scen, commit = sys.argv[1:5]
rows = {}
total = None
for line in open(incl):
    m = re.match(r'\s*([\d,]+) \([\s\d.]+%\)\s+(.*)', line)
    if not m: continue
    n = int(m.group(1).replace(',', '')); name = m.group(2)
    if 'PROGRAM TOTALS' in name: total = n; continue
    rows.setdefault(name, n)
def get(pat):
    return max([n for k, n in rows.items() if re.search(pat, k)] or [0])
s = json.load(open(summ))
sim = s['simulated_time_s']; nd = s['derivative_evaluations']
parts = [('whole process', total),
         ('run loop (simulate)', get(r'fdyn::simulate\(')),
         ('  rotors (RotorModel::evaluate)', get(r'fdyn::RotorModel::evaluate\(fdyn::RotorState const&, fdyn::RotorInput const&, fdyn::RotorState&, fdyn::RotorLoads&\) const \[')),
         ('    blade elements (blade_loads)', get(r'RotorModel::blade_loads')),
         ('  wing and tail strips (surface_loads)', get(r'fdyn::surface_loads\(')),
         ('  fuselage', get(r'fdyn::fuselage_loads\(')),
         ('output files (write_run_files)', get(r'write_run_files')),
         ('loading the scenario', get(r'fdyn::load_scenario\(')),
         ]
print(f"callgrind instruction profile of `fdyn run {scen.split('/')[-1]}` (commit {commit})")
print(f"simulated {sim:g} s, {s['steps']} RK4 steps, {nd} derivative evaluations")
print()
print(f"| part | instructions [M] | share |")
print(f"|---|---|---|")
for name, n in parts:
    print(f"| {name.strip()} | {n/1e6:.0f} | {100*n/total:.1f} % |")
elements = nd * 2 * 3 * 10   # 2 rotors x 3 blades x 10 Gauss points per derivative
print()
print(f"element evaluations in the derivatives: {elements/1e6:.2f} M = {elements/sim:.0f} per simulated second")
print(f"instructions per element (blade_loads incl. per-blade set-up, output evaluations counted as extra): {get(r'RotorModel::blade_loads')/elements:.0f}")
print(f"instructions per simulated second: {total/sim/1e6:.1f} M; outside the rotors: {100*(1-parts[2][1]/total):.0f} %")
EOF
