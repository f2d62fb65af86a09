#!/bin/bash
# The committed experiment results are those of this code: a few trials of
# several sweeps (one shard each, the unsharded sweep's seeds) must give rows
# equal to the committed experiments/results/NAME/results.csv rows, every
# column but the wall-clock trial_wall_s. A change that moves a controller,
# simulator or analysis number fails here; a deliberate one regenerates the
# results (experiments/README.md).
#   committed_rows_test.sh SWARM_GS SOURCE_DIR
set -u
export LC_ALL=C
gs=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$src" || exit 1

fail=0
# name:shard, 2-3 trials each, spread over the grid points and reps (the memory
# one with boundary points banned, the dead end at 60 deg with the escape rule)
for run in table4_1:1/60 table4_1_memory:14/250 table4_2:1/20 table4_3:3/67 table4_4:20/210 fig4_2_side:2/50; do
  name=${run%%:*}
  shard=${run#*:}
  out=$work/$name
  if ! timeout 60 "$gs" sweep "experiments/$name.yaml" --reps 20 --shard "$shard" --jobs 1 \
      --no-figures --no-progress --out "$out" > "$work/$name.log" 2>&1; then
    echo "$name: sweep failed:"; cat "$work/$name.log"; fail=1; continue
  fi
  committed=experiments/results/$name/results.csv
  # trial_wall_s is the last column of every results.csv
  if [ "$(head -1 "$out/results.csv")" != "$(head -1 "$committed")" ]; then
    echo "$name: columns differ: $(head -1 "$out/results.csv")"; fail=1; continue
  fi
  rows=$(tail -n +2 "$out/results.csv" | wc -l)
  if [ "$rows" -lt 2 ]; then echo "$name: only $rows rows"; fail=1; continue; fi
  tail -n +2 "$committed" | sed 's/,[^,]*$//' | sort > "$work/$name.committed"
  missing=$(tail -n +2 "$out/results.csv" | sed 's/,[^,]*$//' | sort | comm -23 - "$work/$name.committed")
  if [ -n "$missing" ]; then
    echo "$name: rows not in $committed (behaviour changed, or the results are stale):"
    echo "$missing"
    fail=1
  else
    echo "$name: $rows rows equal the committed ones"
  fi
done
exit $fail
