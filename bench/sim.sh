#!/usr/bin/env bash
# ./swarm bench sim: simulated world + controller throughput, one thread,
# headless, N = 5 (Table 4-1 scene), 50, 500, 5000 at ~5 robots per 1.5 m^2.
# Prints: robots=N robot_ticks_per_s=X bytes_per_robot=Y
# Optional argument: robot-ticks per case (default 2e7).
set -euo pipefail
BUILD="${BUILD:-$(cd "$(dirname "$0")/.." && pwd)/build}"
bin="$BUILD/bench/sim_bench"
[ -x "$bin" ] || { echo "sim bench: $bin not built (target sim_bench)" >&2; exit 1; }
exec "$bin" "$@"
