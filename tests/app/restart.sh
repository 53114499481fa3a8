#!/usr/bin/env bash
# Checkpoints and restarts end to end: a run continued from a mid-run checkpoint, and a
# run stopped by SIGTERM then continued, both give the files of an uninterrupted run bit
# for bit (ledger.csv, forces.csv, ledger.h5, probes.csv, probes.h5, the .pvd series,
# every .vtu frame, every PNG picture and summary.json's counters); damaged checkpoints and checkpoints of
# another case are refused with exit 1. The exit status decides: 0 passed, 1 failed.
# Usage: restart.sh DELTASPH CASE.toml WORK_DIR
# shellcheck source=common.sh
source "$(dirname "$0")/common.sh" "$@"
# shellcheck source=run_files.sh
source "$(dirname "$0")/run_files.sh"
shopt -s nullglob
pid= # a run in the background, stopped if the test fails before it ends
trap 'test -z "$pid" || kill "$pid" 2>/dev/null || true' EXIT
# With the walls' transport of the defaults, so that its counts cross the restart too.
settings=(--set resolution.D_over_dx=8 --set time.end=3.0 --set time.vtu_every=0.5
  --set time.png_every=1.0 --set time.checkpoint_every=1.0 --set 'render.size=[400,100]'
  --set scheme.wall_transport=no_penetration)
run() {
  "$app" run "$case" "${settings[@]}" "$@"
}

same_outputs() { # the files of two run folders agree byte for byte
  local f d n
  for f in ledger.csv forces.csv probes.csv particles.pvd body.pvd trackers.pvd; do
    test -s "$1/$f" || fail "$1/$f is missing or empty"
    cmp "$1/$f" "$2/$f" || fail "$f differs between $1 and $2"
  done
  for d in particles trackers body png; do
    n=0
    for f in "$1/$d"/*.vtu "$1/$d"/*.png; do
      cmp "$f" "$2/$d/${f##*/}" || fail "$d/${f##*/} differs between $1 and $2"
      n=$((n + 1))
    done
    test "$n" -gt 0 || fail "no files in $1/$d"
  done
  dump_ledger_h5 "$1" "$work/a.txt"
  dump_ledger_h5 "$2" "$work/b.txt"
  cmp "$work/a.txt" "$work/b.txt" || fail "ledger.h5 differs between $1 and $2"
  h5dump "$1/probes.h5" | tail -n +2 >"$work/a.probes" || fail "h5dump $1/probes.h5"
  h5dump "$2/probes.h5" | tail -n +2 >"$work/b.probes" || fail "h5dump $2/probes.h5"
  grep -q 'DATASET "' "$work/a.probes" || fail "no probe in $1/probes.h5"
  cmp "$work/a.probes" "$work/b.probes" || fail "probes.h5 differs between $1 and $2"
  summary_figures "$1/summary.json" >"$work/a.summary" || fail "$(cat "$work/a.summary")"
  summary_figures "$2/summary.json" >"$work/b.summary" || fail "$(cat "$work/b.summary")"
  diff "$work/a.summary" "$work/b.summary" || fail "summary.json differs between $1 and $2"
  # The last checkpoint is the same one, in its own folder.
  local last_a last_b
  last_a=$(grep -o '"last_checkpoint": "[^"]*"' "$1/summary.json" | cut -d'"' -f4) || true
  last_b=$(grep -o '"last_checkpoint": "[^"]*"' "$2/summary.json" | cut -d'"' -f4) || true
  test -n "$last_a" || fail "$1/summary.json names no last checkpoint"
  test "${last_a##*/}" = "${last_b##*/}" || fail "last checkpoints $last_a and $last_b"
}

run --out "$work/whole" 2>"$work/whole.log" || fail "the uninterrupted run: $(tail -n 3 "$work/whole.log")"
checkpoints=("$work/whole/checkpoints"/checkpoint_[0-9][0-9][0-9][0-9][0-9][0-9].h5)
test ${#checkpoints[@]} -ge 2 || fail "fewer than two checkpoints: ${checkpoints[*]}"
mid=${checkpoints[0]##*/}
pngs=("$work/whole/png"/*.png)
test ${#pngs[@]} -ge 4 || fail "only ${#pngs[@]} pictures in $work/whole/png"
echo "the uninterrupted run: ${#checkpoints[@]} checkpoints, ${#pngs[@]} pictures"

# Continued from the first checkpoint, into a copy of the folder (the case is the checkpoint's).
cp -r "$work/whole" "$work/again"
"$app" run --restart "$work/again/checkpoints/$mid" 2>"$work/again.log" ||
  fail "restart: $(tail -n 3 "$work/again.log")"
grep -q "restarting from" "$work/again.log" || fail "no restart message"
same_outputs "$work/whole" "$work/again"
# It went on from the checkpoint's step, not from the start (checkpoint_NNNNNN.h5).
step=${mid#checkpoint_}
step=$((10#${step%.h5}))
grep -q "\"restarted_from_step\": $step," "$work/again/summary.json" ||
  fail "summary does not say restarted from step $step"
echo "restart from $mid: outputs identical"

# A truncated checkpoint and one with a flipped byte are refused with exit 1.
head -c 5000 "$work/whole/checkpoints/$mid" >"$work/truncated.h5"
status=0
"$app" run --restart "$work/truncated.h5" --out "$work/bad" 2>"$work/bad.log" || status=$?
test $status -eq 1 || fail "a truncated checkpoint gave exit status $status, not 1: $(cat "$work/bad.log")"
grep -q "truncated.h5" "$work/bad.log" || fail "the message does not name the file"
cp "$work/whole/checkpoints/$mid" "$work/flipped.h5"
size=$(wc -c <"$work/flipped.h5")
printf '\377' | dd of="$work/flipped.h5" bs=1 seek=$((size - 20000)) conv=notrunc 2>/dev/null
status=0
"$app" run --restart "$work/flipped.h5" --out "$work/bad" 2>"$work/bad.log" || status=$?
test $status -eq 1 || fail "a damaged checkpoint gave exit status $status, not 1: $(cat "$work/bad.log")"
cat "$work/bad.log"
# A checkpoint of another case is refused, quoting what differs.
status=0
run --restart "$work/whole/checkpoints/$mid" --set fluid.Re=123 --out "$work/bad" 2>"$work/bad.log" || status=$?
test $status -eq 1 || fail "a checkpoint of another case gave exit status $status, not 1"
grep -q "another case" "$work/bad.log" || fail "no 'another case' in: $(cat "$work/bad.log")"
cat "$work/bad.log"

# Restarting into a folder without the run's series is refused before anything is written.
status=0
"$app" run --restart "$work/whole/checkpoints/$mid" --out "$work/elsewhere" 2>"$work/bad.log" || status=$?
test $status -eq 1 || fail "a restart into another folder gave exit status $status, not 1"
grep -q "particles.pvd is missing" "$work/bad.log" || fail "no reason in: $(cat "$work/bad.log")"
test ! -e "$work/elsewhere" || fail "the refused restart wrote into $work/elsewhere"

# SIGTERM after the first checkpoint: exit 143, a checkpoint, then a restart that ends
# with the files of the uninterrupted run.
"$app" run "$case" "${settings[@]}" --out "$work/stopped" 2>"$work/stopped.log" &
pid=$! # deltasph itself, not a subshell (as `run ... &` would be: a function runs in one)
first_checkpoint "$work/stopped" $pid "$work/stopped.log" 60
kill -TERM $pid
status=0
wait $pid || status=$?
pid=
test $status -eq 143 || fail "SIGTERM gave exit status $status, not 143: $(tail -n 3 "$work/stopped.log")"
grep -q "stopped by SIGTERM" "$work/stopped.log" || fail "no message"
grep -q '"status": "interrupted"' "$work/stopped/summary.json" || fail "the summary does not say interrupted"
last=$(grep -o '"last_checkpoint": "[^"]*"' "$work/stopped/summary.json" | cut -d'"' -f4) || true
test -f "$last" || fail "the summary names no checkpoint"
echo "stopped: $(grep 'stopped by' "$work/stopped.log")"
"$app" run --restart "$last" 2>"$work/resumed.log" || fail "resume: $(tail -n 3 "$work/resumed.log")"
same_outputs "$work/whole" "$work/stopped"
echo "SIGTERM, then restart from $(basename "$last"): outputs identical"
