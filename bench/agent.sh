#!/usr/bin/env bash
# robot_agent footprint and control-loop timing (robot_agent/README_hardware.md).
# Builds robot_agent as the robot gets it (Cyclone DDS only, MinSizeRel, the
# toolchain file's size flags) into $BUILD-robot, starts it idle (participant
# up, no trial) per body and camera setting, waits for it to settle and reads
# /proc/PID/status and /proc/PID/maps. One line per case:
#   agent_footprint body=B camera=on|off vmrss_kb=N vmhwm_kb=N libs=N binary_kb=N
# then the 100 Hz loop over AGENT_LOOP_S seconds (default 60), under normal
# scheduling and (when permitted) SCHED_FIFO 50 as `--loop-priority 50` runs it:
#   agent_loop period_p50_us=N period_p99_us=N period_max_us=N overruns=N sched=other|fifo50
# Asserts nothing. Hardware is faked at the device boundary (fake dsPIC,
# fake e-puck2 I2C endpoint, fake V4L2 device); the capture, classifier,
# codecs and DDS are the real code.
set -euo pipefail
ROOT="${ROOT:-$(cd "$(dirname "$0")/.." && pwd)}"
BUILD="${BUILD:-$ROOT/build}"
RB="${BUILD}-robot"
SETTLE_S="${AGENT_SETTLE_S:-4}"
if [ ! -f "$RB/CMakeCache.txt" ]; then
  cmake -S "$ROOT" -B "$RB" -DCMAKE_BUILD_TYPE=MinSizeRel -DSWARM_ROBOT_ONLY=ON -DSWARM_WITH_FASTDDS=OFF \
    -DSWARM_BUILD_TESTS=OFF -DSWARM_BUILD_BENCH=OFF \
    -DCMAKE_CXX_FLAGS="-ffunction-sections -fdata-sections" -DCMAKE_EXE_LINKER_FLAGS="-Wl,--gc-sections" >/dev/null
fi
cmake --build "$RB" -j "${SWARM_JOBS:-2}" --target robot_agent >/dev/null
AGENT="$RB/robot_agent/robot_agent"
binary_kb=$(( $(stat -c %s "$AGENT") / 1024 ))
domain=$(( 200 + RANDOM % 30 ))

measure() {  # body camera args...
  local body=$1 camera=$2; shift 2
  local log; log=$(mktemp)
  "$AGENT" --id bench-1 --dds cyclonedds --domain "$domain" --body "$body" "$@" --log-level warn >"$log" 2>&1 &
  local pid=$!
  sleep "$SETTLE_S"
  if ! kill -0 "$pid" 2>/dev/null; then
    echo "agent_footprint body=$body camera=$camera error=exited: $(tail -1 "$log")"; rm -f "$log"; return
  fi
  local rss hwm libs
  rss=$(awk '/^VmRSS/{print $2}' "/proc/$pid/status")
  hwm=$(awk '/^VmHWM/{print $2}' "/proc/$pid/status")
  libs=$(awk '$6 ~ /\.so/ {print $6}' "/proc/$pid/maps" | sort -u | wc -l)
  kill -TERM "$pid"
  for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  kill -KILL "$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
  rm -f "$log"
  echo "agent_footprint body=$body camera=$camera vmrss_kb=$rss vmhwm_kb=$hwm libs=$libs binary_kb=$binary_kb"
}

measure epuck-spi off --body-opt spi=fake --body-opt camera=off
measure epuck-spi on --body-opt spi=fake --body-opt camera=fake
if "$AGENT" --help | grep -q pipuck; then
  measure pipuck off --body-opt i2c=fake --body-opt camera=off
  measure pipuck on --body-opt i2c=fake --body-opt camera=fake
fi
script=$(mktemp --suffix=.txt)
printf 'frame 1 0 0 0 0 0 0 0 0\nend zeros\n' >"$script"
measure replay off --replay "$script"
rm -f "$script"

cmake --build "$BUILD" -j "${SWARM_JOBS:-2}" --target agent_loop_bench >/dev/null
"$BUILD/bench/agent_loop_bench" "${AGENT_LOOP_S:-60}" 0
"$BUILD/bench/agent_loop_bench" "${AGENT_LOOP_S:-60}" 50 ||
  echo "agent_loop sched=fifo50 error=not permitted here (needs root or CAP_SYS_NICE)"
