#!/usr/bin/env bash
# fdyn's five tiltrotor flight cases against JSBSim's AH-1S helicopter script, side by side, as
# whole processes (start-up and output files included), in alternating pairs.
#
# One pair = the five cases `fdyn run data/scenarios/tiltrotor_case{1..5}_*.yaml` one after the
# other (RTF = their simulated seconds / their wall seconds), then JSBSim's
# scripts/ah1s_flight_test.xml (2800 s simulated). Odd pairs run fdyn first, even pairs JSBSim first,
# so a change of machine load hits both sides. Prints each pair, the median and spread of both
# real-time factors and of their ratio, the machine and the commit.
#
# JSBSim is built from the shared copy (../shared/anchors/jsbsim, or JSBSIM_ANCHOR) outside the
# repository, by its own build.sh, into JSBSIM_BUILD (default: a folder under the temp dir). fdyn
# is taken from BUILD_DIR (default build/; build it first with scripts/build.sh).
#
# FDYN_SET="FIELD=VALUE ..." runs the cases with those settings (`fdyn run --set`), e.g.
# FDYN_SET="integrator.step=0.01" for the step-policy trade-off (bench/step_policy.py).
#
# Usage: bench/vs_jsbsim.sh [PAIRS (default 5)] [OUTPUT_FILE (also written, e.g. bench/results/vs_jsbsim.txt)]
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
pairs=${1:-5}
out_file=${2:-}
anchor=${JSBSIM_ANCHOR:-$(cd "$repo/.." && pwd)/shared/anchors/jsbsim}
[[ -d $anchor ]] || anchor=/work/shared/anchors/jsbsim
fdyn=$repo/${BUILD_DIR:-build}/fdyn
[[ -x $fdyn ]] || { echo "vs_jsbsim: $fdyn not found; run scripts/build.sh first" >&2; exit 2; }
[[ -x $anchor/build.sh ]] || { echo "vs_jsbsim: JSBSim copy not found at $anchor (set JSBSIM_ANCHOR)" >&2; exit 2; }
jsb=$("$anchor/build.sh" "${JSBSIM_BUILD:-$(dirname "$(mktemp -u)")/jsbsim-anchor-build}")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

cases=(tiltrotor_case1_conversion tiltrotor_case2_box tiltrotor_case3_turns tiltrotor_case4_spirals
       tiltrotor_case5_hover_climb)
jsb_script=scripts/ah1s_flight_test.xml
# Simulated seconds of the JSBSim script: the end time of its <run> element.
jsb_sim=$(sed -n 's/.*<run[^>]*end="\([0-9.]*\)".*/\1/p' "$anchor/$jsb_script" | head -1)

now() { echo "$EPOCHREALTIME"; }
settings=()
for kv in ${FDYN_SET:-}; do settings+=(--set "$kv"); done
run_fdyn() {  # prints "simulated_seconds wall_seconds" of the five cases together
  local sim=0 t0 t1 s
  t0=$(now)
  for c in "${cases[@]}"; do
    # Exit 5 (a metric outside its stated limit) is a result of the case, not a failed run.
    "$fdyn" run -q "$repo/data/scenarios/$c.yaml" -o "$work/$c" "${settings[@]}" >/dev/null 2>"$work/err" || [[ $? == 5 ]] \
      || { cat "$work/err" >&2; echo "vs_jsbsim: fdyn run $c failed" >&2; exit 1; }
  done
  t1=$(now)
  for c in "${cases[@]}"; do
    s=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["simulated_time_s"])' "$work/$c/summary.json")
    sim=$(python3 -c "print($sim + $s)")
  done
  python3 -c "print($sim, $t1 - $t0)"
}
run_jsb() {  # prints "simulated_seconds wall_seconds"
  local t0 t1
  mkdir -p "$work/jsb"
  t0=$(now)
  (cd "$work/jsb" && "$jsb" --root="$anchor" --script="$jsb_script" >/dev/null 2>&1)
  t1=$(now)
  python3 -c "print($jsb_sim, $t1 - $t0)"
}

report() {
  echo "fdyn (five tiltrotor cases, individual blades) vs JSBSim (AH-1S script), whole processes"
  echo "machine: $(uname -sm), $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) cores"
  echo "commit:  $(git -C "$repo" rev-parse --short HEAD)$(git -C "$repo" diff --quiet HEAD -- src apps data 2>/dev/null || echo ' (modified)'), $(date -u '+%Y-%m-%d %H:%M UTC')"
  echo "load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
  echo
  printf '%-5s %-6s %10s %10s %10s %10s %8s\n' pair first "fdyn [s]" "fdyn RTF" "JSBSim [s]" "JSBSim RTF" ratio
  local rows=()
  for ((i = 1; i <= pairs; i++)); do
    local f j first
    if ((i % 2)); then first=fdyn; f=$(run_fdyn); j=$(run_jsb); else first=JSBSim; j=$(run_jsb); f=$(run_fdyn); fi
    read -r fs fw <<<"$f"
    read -r js jw <<<"$j"
    local row
    row=$(python3 -c "fs,fw,js,jw=$fs,$fw,$js,$jw; fr=fs/fw; jr=js/jw; print(f'{fw:.3f} {fr:.1f} {jw:.3f} {jr:.1f} {fr/jr:.3f} {fs:g} {js:g}')")
    rows+=("$row")
    read -r a b c d e _ <<<"$row"
    printf '%-5s %-6s %10s %10s %10s %10s %8s\n' "$i" "$first" "$a" "$b" "$c" "$d" "$e"
  done
  printf '%s\n' "${rows[@]}" | python3 -c '
import statistics, sys
r = [list(map(float, l.split())) for l in sys.stdin if l.strip()]
def s(col, fmt):
    v = sorted(x[col] for x in r)
    return f"median {statistics.median(v):{fmt}} (range {v[0]:{fmt}} to {v[-1]:{fmt}})"
print()
print("fdyn RTF:   " + s(1, ".1f"))
print("JSBSim RTF: " + s(3, ".1f"))
print("ratio fdyn/JSBSim: " + s(4, ".3f"))
print(f"simulated per pair: fdyn {r[-1][5]:g} s (five cases), JSBSim {r[-1][6]:g} s")'
  # The cases' integrator as run (summary.json: method, simulated time / steps), and the wall time
  # per derivative evaluation (whole processes) against the time that would match JSBSim's RTF.
  printf '%s\n' "${rows[@]}" >"$work/rows"
  # The two rotors' loads alone (bench_rotor: the shipped rotor file, loads without the hub
  # acceleration response, median of 5 repetitions), a lower bound of one evaluation's cost.
  local bench_rotor=$repo/${BUILD_DIR:-build}/bench/bench_rotor
  if [[ -x $bench_rotor ]]; then
    "$bench_rotor" --benchmark_filter='^BM_RotorShipped$' --benchmark_repetitions=5 --benchmark_min_time=0.2 \
      --benchmark_format=json >"$work/rotor.json" 2>/dev/null || rm -f "$work/rotor.json"
  fi
  python3 - "$work" "${cases[@]}" <<'PY'
import json, statistics, sys
work, cases = sys.argv[1], sys.argv[2:]
r = [list(map(float, l.split())) for l in open(f"{work}/rows") if l.strip()]
pol, evals, sim, settings = [], 0, 0.0, []
for c in cases:
    s = json.load(open(f"{work}/{c}/summary.json"))
    pol.append(f"{s['integrator']} {1000 * s['simulated_time_s'] / s['steps']:.3g} ms")
    evals += s["derivative_evaluations"]
    sim += s["simulated_time_s"]
    settings = s.get("settings", [])
print("fdyn integrator: " + ", ".join(sorted(set(pol))) + (" (--set " + " ".join(settings) + ")" if settings else ""))
wall = statistics.median(x[0] for x in r)
jrtf = statistics.median(x[3] for x in r)
print(f"derivative evaluations: {evals} per pair = {evals / sim:.0f} per simulated second")
print(f"fdyn wall time per evaluation (whole processes, median): {1e6 * wall / evals:.2f} us;"
      f" at JSBSim's median RTF: {1e6 * sim / jrtf / evals:.2f} us")
try:
    b = json.load(open(f"{work}/rotor.json"))["benchmarks"]
    t = [x["real_time"] * {"ns": 1e-3, "us": 1.0}[x["time_unit"]] for x in b if x.get("run_type") == "iteration"]
    rotor_us = 2 * statistics.median(t)
    budget_us = 1e6 * sim / jrtf / evals
    print(f"two rotors' loads alone (bench_rotor BM_RotorShipped, {b[0].get('label', '')}, no hub acceleration"
          f" response, median of {len(t)}): {rotor_us:.2f} us per evaluation = {100 * rotor_us / budget_us:.0f} %"
          " of the time per evaluation that matches JSBSim")
    wall_us = 1e6 * wall / evals
    rest = f"everything else (airframe, coupling, controller, integrator, start-up, output files): now {wall_us - rotor_us:.2f} us per evaluation; "
    if budget_us > rotor_us:
        need = (wall_us - rotor_us) / (budget_us - rotor_us)
        rest += f"to match JSBSim it may take {budget_us - rotor_us:.2f} us "
        rest += f"({need:.2f}x less)" if need > 1.0 else f"(already within it: {100 * (1.0 - need):.0f} % to spare)"
    else:
        rest += "to match JSBSim nothing is left for it (the rotors alone take more)"
    print(rest)
except (OSError, KeyError, ValueError, IndexError):
    print("two rotors' loads alone: bench_rotor not built (scripts/build.sh builds it)")
PY
  echo "load average at end: $(cut -d' ' -f1-3 /proc/loadavg)"
}

if [[ -n $out_file ]]; then
  mkdir -p "$(dirname "$out_file")"
  report | tee "$out_file.tmp"
  mv "$out_file.tmp" "$out_file"
else
  report
fi
