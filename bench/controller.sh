#!/usr/bin/env bash
# ./swarm bench controller [TICKS]: controller step cost in ns per 10 ms tick
# (empty memory; 200 remembered points), then robot_agent's resident memory
# (VmRSS idle / running, VmHWM) with each DDS vendor. One key=value line per case.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${BUILD:-$ROOT/build}"
exe="$BUILD/bench/controller_bench"
agent="$BUILD/robot_agent/robot_agent"
[ -x "$exe" ] || { echo "controller_bench not built ($exe)" >&2; exit 1; }
taskset -c 0 "$exe" step "${1:-2000000}"
script="$ROOT/robot_agent/controller/testdata/golden_script.txt"
if [ -x "$agent" ]; then
  "$exe" rss "$agent" fastdds 58 "$script"
  "$exe" rss "$agent" cyclonedds 59 "$script"
else
  echo "robot_agent not built ($agent): skipping the memory cases" >&2
fi
