#!/usr/bin/env bash
# A run driven to divergence (the body at 20 U crushes the fluid) exits 2, names its last
# good checkpoint in the message and keeps it. A restart from that checkpoint reads it
# and, being bit for bit the same run (the case cannot be changed on a restart), diverges
# again at the same step and particle: exit 2 again, with the same diagnosis.
# Usage: diverging.sh DELTASPH CASE.toml WORK_DIR
# shellcheck source=common.sh
source "$(dirname "$0")/common.sh" "$@"
rm -f "$work.log"
settings=(--set resolution.D_over_dx=8 --set 'body[0].motion.velocity=[20.0,0.0]'
  --set time.end=1 --set time.checkpoint_every=0.05 --set render.enabled=false
  --set time.vtu_every=0)
status=0
"$app" run "$case" "${settings[@]}" --out "$work" 2>"$work.log" || status=$?
cat "$work.log"
test $status -eq 2 || fail "the diverging run gave exit status $status, not 2"
grep -Eq 'the last good checkpoint is .*checkpoint_0000[0-9][0-9]\.h5' "$work.log" ||
  fail "the message names no last good checkpoint"
f=$(grep -o 'the last good checkpoint is [^ ]*\.h5' "$work.log" | cut -d' ' -f6) || true
test -f "$f" || fail "the last good checkpoint $f is not kept"
grep -q '"status": "diverged"' "$work/summary.json" || fail "the summary does not say diverged"

diagnosis=$(grep -o 'the run diverged at [^;]*' "$work.log") || true
test -n "$diagnosis" || fail "the message does not say where the run diverged"

status=0
"$app" run --restart "$f" 2>"$work.restart.log" || status=$?
cat "$work.restart.log"
grep -q "restarting from $f at t = " "$work.restart.log" || fail "the restart does not say it restarts from $f"
test $status -eq 2 || fail "the restart from $f gave exit status $status, not 2 (it diverges again)"
again=$(grep -o 'the run diverged at [^;]*' "$work.restart.log") || true
test "$again" = "$diagnosis" || fail "the restart diverged otherwise: '$again', not '$diagnosis'"
test -f "$f" || fail "the restart did not keep $f"
# Until it writes another, the checkpoint it started from is its last good one.
grep -q "the last good checkpoint is $f" "$work.restart.log" ||
  fail "the restart's message does not name $f as its last good checkpoint"
echo "diverged, and again after the restart from ${f##*/}: $diagnosis"
