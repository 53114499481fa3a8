#!/bin/sh
# Checkpoints and restarts end to end: a run continued from a mid-run checkpoint, and a
# run stopped by SIGTERM then continued, both give the files of an uninterrupted run bit
# for bit; damaged checkpoints and checkpoints of another case are refused with exit 1.
# Usage: restart.sh DELTASPH CASE.toml WORK_DIR
set -u
app=$1
case=$2
work=$3
rm -rf "$work"
mkdir -p "$work"
fail() {
  echo "FAILED: $*"
  exit 1
}
settings="--set resolution.D_over_dx=8 --set time.end=3.0 --set time.vtu_every=0.5
  --set time.png_every=1.0 --set time.checkpoint_every=1.0 --set render.size=[400,100]"
run() {
  # shellcheck disable=SC2086 # the settings are words
  "$app" run "$case" $settings "$@"
}
same_outputs() { # the files of two run folders agree byte for byte
  for f in ledger.csv forces.csv particles.pvd trackers.pvd; do
    cmp "$1/$f" "$2/$f" || fail "$f differs between $1 and $2"
  done
  for d in particles trackers body; do
    for f in "$1/$d"/*.vtu; do
      cmp "$f" "$2/$d/$(basename "$f")" || fail "$d/$(basename "$f") differs"
    done
  done
  h5dump -d /Ps_V "$1/ledger.h5" | tail -n +2 >"$work/a.txt"
  h5dump -d /Ps_V "$2/ledger.h5" | tail -n +2 >"$work/b.txt"
  cmp "$work/a.txt" "$work/b.txt" || fail "ledger.h5 differs"
}

run --out "$work/whole" 2>"$work/whole.log" || fail "the uninterrupted run: $(tail -3 "$work/whole.log")"
ls "$work/whole/checkpoints" | grep -q 'checkpoint_0000[0-9][0-9].h5' || fail "no checkpoints"
mid=$(ls "$work/whole/checkpoints" | head -n 1)

# Continued from the first checkpoint, into a copy of the folder (the case is the checkpoint's).
cp -r "$work/whole" "$work/again"
"$app" run --restart "$work/again/checkpoints/$mid" 2>"$work/again.log" ||
  fail "restart: $(tail -3 "$work/again.log")"
grep -q "restarting from" "$work/again.log" || fail "no restart message"
same_outputs "$work/whole" "$work/again"
# It went on from the checkpoint's step, not from the start (checkpoint_NNNNNN.h5).
step=$(echo "$mid" | sed 's/checkpoint_0*\([0-9][0-9]*\)\.h5/\1/')
grep -q "\"restarted_from_step\": $step," "$work/again/summary.json" ||
  fail "summary does not say restarted from step $step"
echo "restart from $mid: outputs identical"

# A truncated checkpoint and one with a flipped byte are refused with exit 1.
head -c 5000 "$work/whole/checkpoints/$mid" >"$work/truncated.h5"
"$app" run --restart "$work/truncated.h5" --out "$work/bad" 2>"$work/bad.log"
test $? -eq 1 || fail "a truncated checkpoint was not refused with 1"
grep -q "truncated.h5" "$work/bad.log" || fail "the message does not name the file"
cp "$work/whole/checkpoints/$mid" "$work/flipped.h5"
size=$(wc -c <"$work/flipped.h5")
printf '\377' | dd of="$work/flipped.h5" bs=1 seek=$((size - 20000)) conv=notrunc 2>/dev/null
"$app" run --restart "$work/flipped.h5" --out "$work/bad" 2>"$work/bad.log"
test $? -eq 1 || fail "a damaged checkpoint was not refused with 1"
cat "$work/bad.log"
# A checkpoint of another case is refused, quoting what differs.
run --restart "$work/whole/checkpoints/$mid" --set fluid.Re=100 --out "$work/bad" 2>"$work/bad.log"
test $? -eq 1 || fail "a checkpoint of another case was not refused with 1"
grep -q "another case" "$work/bad.log" || fail "no 'another case' in: $(cat "$work/bad.log")"
cat "$work/bad.log"

# Restarting into a folder without the run's series is refused before anything is written.
"$app" run --restart "$work/whole/checkpoints/$mid" --out "$work/elsewhere" 2>"$work/bad.log"
test $? -eq 1 || fail "a restart into another folder was not refused with 1"
grep -q "particles.pvd is missing" "$work/bad.log" || fail "no reason in: $(cat "$work/bad.log")"
test ! -e "$work/elsewhere" || fail "the refused restart wrote into $work/elsewhere"

# SIGTERM after the first checkpoint: exit 143, a checkpoint, then a restart that ends
# with the files of the uninterrupted run.
# shellcheck disable=SC2086
"$app" run "$case" $settings --out "$work/stopped" 2>"$work/stopped.log" &
pid=$! # deltasph itself, not a subshell
waited=0
while ! ls "$work/stopped/checkpoints" 2>/dev/null | grep -q h5; do
  sleep 0.1
  waited=$((waited + 1))
  test $waited -lt 600 || fail "no checkpoint after 60 s"
done
kill -TERM $pid
wait $pid
status=$?
test $status -eq 143 || fail "SIGTERM gave exit status $status, not 143: $(tail -3 "$work/stopped.log")"
grep -q "stopped by SIGTERM" "$work/stopped.log" || fail "no message"
last=$(grep -o '"last_checkpoint": "[^"]*"' "$work/stopped/summary.json" | cut -d'"' -f4)
test -f "$last" || fail "the summary names no checkpoint"
echo "stopped: $(grep 'stopped by' "$work/stopped.log")"
"$app" run --restart "$last" 2>"$work/resumed.log" || fail "resume: $(tail -3 "$work/resumed.log")"
same_outputs "$work/whole" "$work/stopped"
echo "SIGTERM, then restart from $(basename "$last"): outputs identical"
