#!/usr/bin/env bash
# ./swarm bench sweep [REPS] [JOBS]: wall time of the full Table 4-1 grid
# (experiments/table4_1.yaml: 9 grid points x REPS, default 20 = 180 trials,
# 5 robots until 95 % coverage or 30 sim-minutes) in batch mode on JOBS
# worker threads (default: all cores), from scratch (a fresh output dir, no
# resume). Prints the sweep's own line plus the machine's load before it:
#   sweep_wall_s=X trials=N trials_per_s=R skipped=0 failed=0 jobs=J load1=L
#   sim_s_total=S trial_wall_s_sum=W   (simulated seconds; summed per-trial wall time)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${BUILD:-$ROOT/build}"
reps="${1:-20}"
jobs="${2:-$(nproc)}"
exe="$BUILD/ground_station/swarm-gs"
cmd=(sweep)
if [ ! -x "$exe" ]; then
  exe="$BUILD/ground_station/sweep/swarm-sweep"
  [ -x "$exe" ] || { echo "sweep bench: neither swarm-gs nor swarm-sweep built in $BUILD" >&2; exit 1; }
fi
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
"$exe" "${cmd[@]}" "$ROOT/experiments/table4_1.yaml" --reps "$reps" --jobs "$jobs" --out "$out" \
  --no-figures --no-progress | grep '^sweep_wall_s='
# Simulated seconds and the trials' own wall time, from results.csv.
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) { if ($i == "sim_time_s") s = i; if ($i == "trial_wall_s") w = i } next }
         { sim += $s; wall += $w }
         END { printf "sim_s_total=%.0f trial_wall_s_sum=%.1f\n", sim, wall }' "$out/results.csv"
