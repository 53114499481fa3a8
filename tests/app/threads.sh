#!/usr/bin/env bash
# A whole run with ghosts (the moving cylinder in its walled tank: body ghosts, wall
# ghosts, the MLS extension, trackers) at --threads 1 and at --threads 2 gives the same
# files byte for byte: ledger.csv, forces.csv, ledger.h5's columns and every .vtu frame of
# the particles, the body and the trackers; summary.json states each run's thread count.
# Usage: threads.sh DELTASPH CASE.toml WORK_DIR
# shellcheck source=common.sh
source "$(dirname "$0")/common.sh" "$@"
# D/dx = 10: 10.9 k fluid and 2.3 k ghost particles (body and walls) and 16.5 k trackers,
# so both threads get work (the ledger's sums go in chunks of 1024 particles, handed out
# four at a time to whichever thread is free); to tU/D = 1, the end of the body's ramp
# (55 steps), frames every 0.25.
settings=(--set resolution.D_over_dx=10 --set time.end=1.0 --set time.vtu_every=0.25
  --set time.checkpoint_every=0 --set render.enabled=false)
for n in 1 2; do
  "$app" run "$case" "${settings[@]}" --threads "$n" --out "$work/threads_$n" \
    2>"$work/threads_$n.log" || fail "the run at --threads $n: $(tail -n 3 "$work/threads_$n.log")"
  tr -d ' \n' <"$work/threads_$n/summary.json" | grep "\"threads\":$n," >/dev/null ||
    fail "summary.json of the run at --threads $n does not say \"threads\": $n"
done
a=$work/threads_1
b=$work/threads_2
grep -o '"fluid": [0-9]*\|"ghost": [0-9]*\|"steps": [0-9]*' "$a/summary.json" | tr '\n' ' '
echo

for f in ledger.csv forces.csv particles.pvd body.pvd trackers.pvd; do
  test -s "$a/$f" || fail "$a/$f is missing or empty"
  cmp "$a/$f" "$b/$f" || fail "$f differs between --threads 1 and --threads 2"
done
for d in particles body trackers; do
  frames=0
  for f in "$a/$d"/*.vtu; do
    test -f "$f" || fail "no $d frames in $a"
    cmp "$f" "$b/$d/${f##*/}" || fail "$d/${f##*/} differs between --threads 1 and --threads 2"
    frames=$((frames + 1))
  done
  test "$(find "$b/$d" -name '*.vtu' | wc -l)" -eq "$frames" || fail "$d: not the same frames"
  echo "$d: $frames frames identical, the last $(basename "$(find "$a/$d" -name '*.vtu' | sort | tail -n 1)")"
done
# ledger.h5 is compared through h5dump (HDF5 may store object times in the file itself);
# the first line of a dump names the file.
for dir in "$a" "$b"; do
  h5dump "$dir/ledger.h5" >"$dir.h5.txt" || fail "h5dump $dir/ledger.h5 exited with $?"
  grep -q '^ *DATASET "t"' "$dir.h5.txt" || fail "the dump of $dir/ledger.h5 has no dataset t"
done
tail -n +2 "$a.h5.txt" | cmp - <(tail -n +2 "$b.h5.txt") || fail "ledger.h5 differs"
echo "--threads 1 and --threads 2: outputs identical"
