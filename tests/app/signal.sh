#!/usr/bin/env bash
# Ctrl-C: a run stopped by SIGINT after its first checkpoint exits 130, says "stopped by
# SIGINT", writes a checkpoint at the step it stopped and names it (message and
# summary.json); a restart from that checkpoint exits 0 and ends with the ledger.csv and
# forces.csv of an uninterrupted run byte for byte.
# Usage: signal.sh DELTASPH CASE.toml WORK_DIR
# shellcheck source=common.sh
source "$(dirname "$0")/common.sh" "$@"
pid= # a run in the background, stopped if the test fails before it ends
trap 'test -z "$pid" || kill "$pid" 2>/dev/null || true' EXIT
settings=(--set resolution.D_over_dx=8 --set time.end=2.0 --set time.vtu_every=1.0
  --set time.checkpoint_every=0.5 --set render.enabled=false)

"$app" run "$case" "${settings[@]}" --out "$work/whole" 2>"$work/whole.log" ||
  fail "the uninterrupted run: $(tail -n 3 "$work/whole.log")"

# A shell without job control starts a background command with SIGINT (and SIGQUIT)
# ignored, as POSIX asks, and exec keeps that; setsid does not undo it either. deltasph
# installs its handler with sigaction whatever it inherited, so it stops on SIGINT even
# then (measured: a plain `deltasph ... &` from a bash script exits 130 on kill -INT). Still,
# a test of Ctrl-C should start the run as a terminal would: `trap - INT` in the subshell
# gives SIGINT its default back before the exec (bash does; dash does not, and neither
# can when this script itself was started with SIGINT ignored, e.g. from `ctest ... &`:
# then the run relies on its sigaction, and passes too). $! is deltasph itself. The
# status 130 and the message show that the signal reached the run: had it been ignored,
# the run would have finished with 0.
(
  trap - INT
  exec "$app" run "$case" "${settings[@]}" --out "$work/stopped" 2>"$work/stopped.log"
) &
pid=$!
first_checkpoint "$work/stopped" "$pid" "$work/stopped.log" 60
kill -INT "$pid"
status=0
wait "$pid" || status=$?
pid=
cat "$work/stopped.log"
test $status -eq 130 || fail "SIGINT gave exit status $status, not 130"
grep -q "stopped by SIGINT" "$work/stopped.log" || fail "no 'stopped by SIGINT' message"
grep -q '"status": "interrupted"' "$work/stopped/summary.json" || fail "the summary does not say interrupted"
named=$(grep -o -- '--restart [^ ]*\.h5' "$work/stopped.log" | cut -d' ' -f2) || true
last=$(grep -o '"last_checkpoint": "[^"]*"' "$work/stopped/summary.json" | cut -d'"' -f4) || true
{ test -n "$last" && test -f "$last"; } || fail "the summary names no checkpoint that exists"
test "$named" = "$last" || fail "the message names $named, the summary $last"
step=$(grep -o 'stopped by SIGINT at t = [^ ]* (step [0-9]*)' "$work/stopped.log" | grep -o '[0-9]*)$' | tr -d ')') || true
test -n "$step" || fail "the message does not give the step where the run stopped"
test "${last##*/}" = "$(printf 'checkpoint_%06d.h5' "$step")" ||
  fail "the checkpoint $last is not the one of step $step, where the run stopped"

"$app" run --restart "$last" 2>"$work/resumed.log" || fail "the restart: $(tail -n 3 "$work/resumed.log")"
grep -q '"status": "finished"' "$work/stopped/summary.json" || fail "the restarted run did not finish"
for f in ledger.csv forces.csv; do
  test -s "$work/whole/$f" || fail "$work/whole/$f is missing or empty"
  cmp "$work/whole/$f" "$work/stopped/$f" || fail "$f of the restarted run differs from the uninterrupted run's"
done
echo "SIGINT at step $step, exit 130, then restart from ${last##*/}: ledger.csv and forces.csv identical"
