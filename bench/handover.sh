#!/usr/bin/env bash
# ./swarm bench handover: how long a lost robot's id is silent before its
# sim stand-in publishes (ground_station/README.md "A robot lost mid-trial"). Runs the
# StandIn.LostAgentIsReplaced* tests HANDOVER_RUNS times (default 5) per
# vendor, each in its own network namespace when permitted, and prints:
#   handover vendor=V runs=N gap_p50_s=F gap_max_s=F failed=N
# (gap: SIGKILL of the agent -> first stand-in telemetry in the log).
# Asserts nothing.
set -uo pipefail
: "${BUILD:?}" "${ROOT:?}"
cmake --build "$BUILD" --target ground_station_test >/dev/null || exit 1
TEST="$BUILD/ground_station/ground_station_test"
RUNS="${HANDOVER_RUNS:-5}"
wrap=()
if unshare -n true 2>/dev/null; then wrap=(unshare -n sh -c 'ip link set lo up && exec "$0" "$@"'); fi
for vendor in FastDds CycloneDds; do
  gaps=() failed=0
  for _ in $(seq "$RUNS"); do
    out=$(timeout 180 "${wrap[@]}" "$TEST" --gtest_filter="StandIn.LostAgentIsReplaced$vendor" 2>&1)
    [ $? -eq 0 ] || failed=$((failed + 1))
    g=$(sed -n 's/.*\[ handover \] [a-z]*: kill -> stand-in telemetry \([0-9.]*\) s.*/\1/p' <<<"$out")
    [ -n "$g" ] && gaps+=("$g")
  done
  printf '%s\n' "${gaps[@]:-}" | sort -n | awk -v v="$vendor" -v n="$RUNS" -v f="$failed" '
    NF { a[++k] = $1 }
    END { p50 = k ? a[int((k + 1) / 2)] : -1; mx = k ? a[k] : -1
          printf "handover vendor=%s runs=%d gap_p50_s=%.2f gap_max_s=%.2f failed=%d\n", tolower(v), n, p50, mx, f }'
done
