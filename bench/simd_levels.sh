#!/usr/bin/env bash
# The kernels' instruction-set levels side by side (math/simd_level.hpp; FDYN_SIMD caps the level of
# one process): per level the shipped rotor's derivative (bench_rotor BM_RotorShipped, median of 5)
# and the five tiltrotor cases as whole processes (`fdyn run`, alternating rounds, median), and
# whether the five histories are the same bytes at every level. Levels this CPU lacks run as the
# widest one it has (the line says which). Usage: bench/simd_levels.sh [ROUNDS] [OUTPUT_FILE]
# (release build in build/; nothing in CI depends on it).
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
rounds=${1:-5}
out_file=${2:-}
fdyn=$repo/${BUILD_DIR:-build}/fdyn
bench=$repo/${BUILD_DIR:-build}/bench/bench_rotor
[[ -x $fdyn && -x $bench ]] || { echo "simd_levels: build fdyn and bench_rotor first (scripts/build.sh)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cases=(tiltrotor_case1_conversion tiltrotor_case2_box tiltrotor_case3_turns tiltrotor_case4_spirals
       tiltrotor_case5_hover_climb)
levels=(baseline avx2 avx512)
median() { sort -g | awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : 0.5 * (a[NR / 2] + a[NR / 2 + 1])}'; }
{
  echo "kernel instruction-set levels: shipped rotor derivative and the five tiltrotor cases"
  echo "machine: $(uname -sm), $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'), $(nproc) cores"
  echo "commit:  $(git -C "$repo" rev-parse --short HEAD), $(date -u '+%Y-%m-%d %H:%M UTC')"
  echo
  for l in "${levels[@]}"; do
    for c in "${cases[@]}"; do
      FDYN_SIMD=$l "$fdyn" run -q "$repo/data/scenarios/$c.yaml" -o "$work/$l/$c" >/dev/null 2>&1 || true
    done
  done
  for r in $(seq "$rounds"); do
    for l in "${levels[@]}"; do
      s=$(date +%s.%N)
      for c in "${cases[@]}"; do
        FDYN_SIMD=$l "$fdyn" run -q "$repo/data/scenarios/$c.yaml" -o "$work/t" >/dev/null 2>&1 || true
      done
      e=$(date +%s.%N)
      echo "$e - $s" | bc >> "$work/$l.wall"
    done
  done
  printf '%-9s %-9s %14s %16s\n' "level" "runs as" "rotor [ns]" "five cases [s]"
  for l in "${levels[@]}"; do
    used=$(FDYN_SIMD=$l "$bench" --benchmark_filter='BM_RotorShipped$' --benchmark_repetitions=5 \
             --benchmark_report_aggregates_only=true 2>/dev/null | awk '/_median/ {print $2}')
    runs=$(FDYN_SIMD=$l "$fdyn" --version 2>/dev/null | sed -n 's/.*kernels: \([a-z0-9]*\).*/\1/p')
    printf '%-9s %-9s %14s %16.3f\n' "$l" "${runs:-?}" "$used" "$(median < "$work/$l.wall")"
  done
  same=yes
  for l in avx2 avx512; do
    for c in "${cases[@]}"; do
      cmp -s "$work/baseline/$c/history.csv" "$work/$l/$c/history.csv" || same=no
    done
  done
  echo
  echo "the five history.csv files the same bytes at every level: $same"
} | if [[ -n $out_file ]]; then tee "$out_file.tmp" && mv "$out_file.tmp" "$out_file"; else cat; fi
