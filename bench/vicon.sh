#!/usr/bin/env bash
# ./swarm bench vicon [SECONDS]: Tracker datagram parse rate on one core, then
# 50 subjects at 200 Hz over UDP -> vicon bridge -> DDS, for all four
# writer/reader vendor pairs, with loss counted end to end. One key=value line per case.
set -euo pipefail
BUILD="${BUILD:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/build}"
exe="$BUILD/bench/vicon_bench"
[ -x "$exe" ] || { echo "vicon_bench not built ($exe)" >&2; exit 1; }
seconds="${1:-5}"
taskset -c 0 "$exe" parse 1   # one core, by definition of the figure
"$exe" udp "$seconds"
