#!/usr/bin/env bash
# ./swarm bench dds [ARGS]: Telemetry throughput (samples/s delivered, lost,
# over 5 s at full rate) and one-way latency p50/p99 at 1 kHz between two
# processes on loopback, for fastdds->fastdds, cyclonedds->cyclonedds,
# fastdds->cyclonedds and cyclonedds->fastdds. One key=value line per pair.
# ARGS go to dds_bench (e.g. --pair fastdds->cyclonedds --duration-s 10).
set -euo pipefail
BUILD="${BUILD:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/build}"
exe="$BUILD/bench/dds_bench"
[ -x "$exe" ] || { echo "dds_bench not built ($exe)" >&2; exit 1; }
exec "$exe" "$@"
