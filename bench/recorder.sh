#!/usr/bin/env bash
# ./swarm bench recorder [SECONDS]: the ground station recorder's sustained
# ingest (SQLite alone, then 100 DDS publishers of Telemetry + MocapPose at
# rising offered rates, per vendor) and the report time of a 10-minute,
# 5-robot log (analysis_bench). One key=value line per case; the headline
# line `recorder samples_per_s=X lost=N` is the highest DDS rate recorded
# with zero loss.
set -euo pipefail
BUILD="${BUILD:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/build}"
exe="$BUILD/bench/recorder_bench"
[ -x "$exe" ] || { echo "recorder_bench not built ($exe)" >&2; exit 1; }
seconds="${1:-5}"
"$exe" sqlite 2000000
best=0
best_lost=0
for vendor in fastdds cyclonedds; do
  for rate in 10000 25000 50000 100000 200000; do
    line=$("$exe" dds "$vendor" "$rate" "$seconds")
    echo "$line"
    lost=$(sed -n 's/.* lost=\([0-9-]*\).*/\1/p' <<<"$line")
    got=$(sed -n 's/.* samples_per_s=\([0-9]*\).*/\1/p' <<<"$line")
    if [ "${lost:-1}" = "0" ] && [ "${got:-0}" -gt "$best" ]; then best=$got; fi
  done
done
echo "recorder samples_per_s=$best lost=$best_lost (highest DDS rate recorded with zero loss, 100 publishers)"
for bench in "$BUILD/bench/analysis_bench" "$BUILD/ground_station/report/analysis_bench"; do
  if [ -x "$bench" ]; then "$bench"; break; fi
done
