#!/usr/bin/env bash
# Instruction profile (callgrind, deterministic on a shared machine) of one whole `fdyn run`
# (default: tiltrotor case 5), split into start-up, the run loop, the rotors, the airframe and the
# output files, with the rotor's element evaluations per simulated second and instructions per
# element. Needs valgrind. Usage: bench/profile_case.sh [SCENARIO] [OUTPUT_FILE]
# To analyse a saved profile instead of running one: PROFILE_CALLGRIND=<callgrind.out>
# PROFILE_RUN_DIR=<its run folder (summary.json)> PROFILE_COMMIT=<commit it was built from>.
# KEEP_PROFILE=<folder> keeps this run's callgrind output and run folder there.
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
scen=${1:-$repo/data/scenarios/tiltrotor_case5_hover_climb.yaml}
out_file=${2:-}
fdyn=$repo/${BUILD_DIR:-build}/fdyn
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
commit=${PROFILE_COMMIT:-$(git -C "$repo" rev-parse --short HEAD)}
if [[ -n ${PROFILE_CALLGRIND:-} ]]; then
  cp "$PROFILE_CALLGRIND" "$work/cg.out"
  mkdir -p "$work/run" && cp "${PROFILE_RUN_DIR:?PROFILE_RUN_DIR needed with PROFILE_CALLGRIND}/summary.json" "$work/run/"
else
  # Exit 5 (a metric outside its stated limit) is a finished run: profile it like any other.
  rc=0
  valgrind --tool=callgrind --callgrind-out-file="$work/cg.out" "$fdyn" run -q "$scen" -o "$work/run" >/dev/null 2>&1 || rc=$?
  if [[ $rc -ne 0 && $rc -ne 5 ]]; then echo "profile_case.sh: fdyn run failed (exit $rc)" >&2; exit "$rc"; fi
  if [[ -n ${KEEP_PROFILE:-} ]]; then mkdir -p "$KEEP_PROFILE" && cp -r "$work/cg.out" "$work/run" "$KEEP_PROFILE/"; fi
fi
callgrind_annotate --inclusive=yes --threshold=100 "$work/cg.out" >"$work/incl.txt" 2>/dev/null
python3 - "$work/incl.txt" "$work/run/summary.json" "$scen" "$commit" <<'EOF' | tee "${out_file:-/dev/null}"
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
def get_sum(pat):  # functions that do not call each other; each once (its largest file:function row)
    best = {}
    for k, n in rows.items():
        if re.search(pat, k):
            fn = k.split(':', 1)[-1]
            best[fn] = max(best.get(fn, 0), n)
    return sum(best.values())
s = json.load(open(summ))
sim = s['simulated_time_s']; nd = s['derivative_evaluations']
# The rotors: RotorModel::evaluate plus the hub acceleration response (a call of its own, or filled
# inside evaluate through accel_blade).
rotor_eval = get(r'fdyn::RotorModel::evaluate\(fdyn::RotorState const&, fdyn::RotorInput const&, fdyn::RotorState&, fdyn::RotorLoads&(, fdyn::RotorAccelerationResponse\*)?\) const \[')
accel_nested = get(r'RotorModel::accel_blade')
accel_own = get(r'RotorModel::acceleration_response\(fdyn::RotorState const&, fdyn::RotorInput const&, fdyn::RotorAccelerationResponse&\) const \[')
parts = [('whole process', total),
         ('run loop (simulate)', get(r'fdyn::simulate\(')),
         ('  rotors (evaluation and acceleration response)', rotor_eval + (0 if accel_nested else accel_own)),
         # The element kernels (one blade per call, from blade_loads) and the blade pass of the
         # individual-blade form (all blades, one per lane: kernel inputs, elements, flap equation,
         # hub-load terms, acceleration response).
         ('    blade elements (element kernels, blade pass)', get_sum(r'fdyn::rotor_detail::(blade_pass|blades?_kernel)_(avx2|baseline)\(')),
         ('    per-blade kernel inputs (blade_input)', get(r'fdyn::RotorModel::blade_input\(')),
         ('    hub acceleration response', accel_nested or accel_own),
         ('  rotor/body acceleration coupling solve', get(r'fdyn::lu_solve<6>|PartialPivLU<Eigen::Matrix<double, 6, 6, 0, 6, 6> >::compute')),
         # (the sums of the rotors' rank-one terms, hub_coupling_add; before them the 6x6 products
         # of hub_coupling, or Eigen's dense ones)
         ('  rotor/body coupling matrices', get(r'fdyn::hub_coupling_add\(|fdyn::hub_coupling\(Eigen::Matrix<double, 3, 3, 0, 3, 3> const&, Eigen::Matrix<double, 3, 3, 0, 3, 3> const&, Eigen::Matrix<double, 6, 6|call_assignment<Eigen::Matrix<double, 6, 6, 0, 6, 6>, Eigen::Product<Eigen::Matrix<double, 6, 6, 0, 6, 6>, Eigen::Matrix<double, 6, 6, 0, 6, 6>, 0>')),
         ('  wing and tail strips (surface_loads)', get(r'fdyn::surface_loads\(')),
         ('  fuselage', get(r'fdyn::fuselage_loads\(')),
         ('  rigid-body derivatives', get(r'fdyn::rigid_body_(derivatives|kinematics)\(')),
         ('  nacelle mass properties (mass_at)', get(r'fdyn::TiltrotorVehicle::mass_at\(')),
         ('  rotor mounting poses (mounting_pose)', get(r'fdyn::mounting_pose\(')),
         ('  controller (autopilot update)', get(r'fdyn::TiltrotorAutopilot::update\(')),
         ('  controller (block diagram update)', get(r'fdyn::BlockDiagram::update\(double')),
         ('output files (write_run_files)', get(r'write_run_files')),
         ('  history.csv', get(r'fdyn::write_history_csv\(')),
         ('  report.html', get(r'fdyn::write_report\(')),
         ('  trajectory.acmi, trajectory.kml', get(r'fdyn::write_trajectory_exports\(')),
         ('loading the scenario', get(r'fdyn::load_scenario\(')),
         ('  reading the YAML files (ConfigNode::load_file)', get(r'fdyn::ConfigNode::load_file\(')),
         ('  initial trim', get(r'fdyn::TiltrotorTrim::trim\(')),
         ]
print(f"callgrind instruction profile of `fdyn run {scen.split('/')[-1]}` (commit {commit})")
print(f"simulated {sim:g} s, {s['steps']} {s.get('integrator', 'rk4').upper()} steps, {nd} derivative evaluations")
print()
print(f"| part | instructions [M] | share |")
print(f"|---|---|---|")
for name, n in parts:
    if n == 0: continue  # (inlined: no function of its own in this build)
    print(f"| {name.strip()} | {n/1e6:.0f} | {100*n/total:.1f} % |")
elements = nd * 2 * 3 * 10   # 2 rotors x 3 blades x 10 Gauss points per derivative
print()
print(f"element evaluations in the derivatives: {elements/1e6:.2f} M = {elements/sim:.0f} per simulated second")
print(f"instructions per element (element kernels and blade pass; the initial trim's evaluations counted as extra): {parts[3][1]/elements:.0f}")
print(f"instructions per simulated second: {total/sim/1e6:.1f} M; outside the rotors: {100*(1-parts[2][1]/total):.0f} %")
EOF
