#!/usr/bin/env bash
# Builds and (optionally) runs the libFuzzer target with clang, independent of
# the project's (gcc) build: the parser has no dependencies.
#   vicon_bridge/fuzz/build_fuzzer.sh [SECONDS]   (default: build only)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
OUT="${OUT:-/tmp/vicon_packet_fuzzer}"
clang++ -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -I"$ROOT" \
  "$ROOT/vicon_bridge/fuzz/tracker_packet_fuzzer.cpp" "$ROOT/vicon_bridge/tracker_packet.cpp" -o "$OUT"
echo "built $OUT"
if [ -n "${1:-}" ]; then
  corpus="$(mktemp -d)"
  "$OUT" -max_len=1100 -max_total_time="$1" -print_final_stats=1 "$corpus"
fi
