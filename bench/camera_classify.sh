#!/usr/bin/env bash
# Camera classification time per frame (robot_agent/camera): 640x480 frames
# shrunk to 160 px (the robot's setting) and, for comparison, classified at
# full width. One key=value line per case; asserts nothing.
set -euo pipefail
BIN="${BUILD:-build}/robot_agent/camera/camera_classify_bench"
[ -x "$BIN" ] || { echo "missing $BIN (build target camera_classify_bench)" >&2; exit 1; }
"$BIN" 300 640 160
"$BIN" 50 640 640
