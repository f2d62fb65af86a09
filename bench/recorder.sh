#!/usr/bin/env bash
# ./swarm bench recorder [SECONDS]: the ground station recorder's sustained
# ingest (SQLite alone, then 100 DDS publishers of Telemetry + MocapPose in 4
# child processes at rising offered rates, per vendor) and the report time of
# a 10-minute, 5-robot log (analysis_bench). One key=value line per case; the
# headline line `recorder samples_per_s=X lost=N` is the highest DDS rate
# recorded with zero loss (N: the loss of that case, so 0; -1 if none was
# loss-free).
#
# Cases (see bench/recorder_bench.cpp):
#   batch=tick10ms  each publisher flushes its samples of a 10 ms tick (write
#                   batching: several samples per datagram), rates up to 250k/s
#   batch=none      every sample its own datagram (the per-datagram limit)
#   fastdds_transport=shm  Fast DDS with only its shared-memory transport and
#                   a deeper port queue (swarm_dds/config/fastdds_shm_only.xml;
#                   a same-host, Fast DDS-only setup: no Cyclone peers then)
# Nothing here needs root; the UDP receive buffer is capped by
# net.core.rmem_max (4 MiB asked; see swarm_dds/README.md).
set -euo pipefail
BUILD="${BUILD:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/build}"
exe="$BUILD/bench/recorder_bench"
[ -x "$exe" ] || { echo "recorder_bench not built ($exe)" >&2; exit 1; }
seconds="${1:-5}"
"$exe" sqlite 2000000

shm_profile="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/swarm_dds/config/fastdds_shm_only.xml"

best=0
best_lost=-1
run() {  # run EXTRA_LABEL ENV... -- ARGS...
  local label="$1"; shift
  local envs=()
  while [ "$1" != "--" ]; do envs+=("$1"); shift; done
  shift
  local line
  line=$(env "${envs[@]}" "$exe" dds "$@")$label
  echo "$line"
  local lost got
  lost=$(sed -n 's/.* lost=\([0-9-]*\).*/\1/p' <<<"$line")
  got=$(sed -n 's/.* samples_per_s=\([0-9]*\).*/\1/p' <<<"$line")
  if [ "${lost:-1}" = "0" ] && [ "${got:-0}" -gt "$best" ]; then best=$got; best_lost=0; fi
}
for vendor in cyclonedds fastdds; do
  for rate in 50000 100000; do run "" -- "$vendor" "$rate" "$seconds" 4 0; done
  for rate in 50000 100000 150000 200000 250000; do run "" -- "$vendor" "$rate" "$seconds" 4 10; done
done
for rate in 100000 150000 200000 250000; do
  run " fastdds_transport=shm" "FASTRTPS_DEFAULT_PROFILES_FILE=$shm_profile" -- fastdds "$rate" "$seconds" 4 10
done
echo "recorder samples_per_s=$best lost=$best_lost (highest DDS rate recorded with zero loss, 100 publishers)"
for bench in "$BUILD/bench/analysis_bench" "$BUILD/ground_station/report/analysis_bench"; do
  if [ -x "$bench" ]; then "$bench"; break; fi
done
