#!/usr/bin/env bash
# The convergence study in miniature: the moving cylinder at D/dx = 8 and 16 over its
# start, each in its own folder; convergence.csv with a finite observed order of the
# Delta terms, and per body the force coefficients' means over the window, which are the
# runs' own summary.json means (the order and Richardson columns need three
# resolutions: NaN here; their arithmetic is tests/test_richardson.cpp's).
# Usage: convergence.sh DELTASPH CASE.toml WORK_DIR (CASE: cases/cylinder.toml)
# shellcheck source=common.sh
source "$(dirname "$0")/common.sh" "$@"
# shellcheck source=json_value.sh
source "$(dirname "$0")/json_value.sh"
"$app" convergence "$case" --resolutions 8,16 --set time.end=1.5 --out "$work" \
  2>"$work/convergence.log" || fail "convergence: $(tail -n 3 "$work/convergence.log")"
for r in 8 16; do
  test -f "$work/D_over_dx_$r/ledger.csv" || fail "no ledger.csv at D/dx = $r"
done
# Each run at its own resolution: the lattice fills the shipped cylinder's 22 m x 5 m tank
# less the cylinder (D = 1 m) at dx = D / r, (110 - pi/4) r^2 particles, within the
# surface's 2 %.
for r in 8 16; do
  n=$(json_value "$work/D_over_dx_$r/summary.json" particles.fluid) || fail "no fluid count at D/dx = $r"
  awk -v n="$n" -v r="$r" 'BEGIN { want = (22 * 5 - 3.14159265 / 4) * r * r; d = n - want
    if (d < 0) d = -d; exit !(d < 0.02 * want) }' ||
    fail "D_over_dx_$r holds $n fluid particles, not (110 - pi/4) $r^2"
done
test -s "$work/convergence.png" || fail "no convergence.png"
test -s "$work/convergence_forces.png" || fail "no convergence_forces.png"
csv="$work/convergence.csv"
cat "$csv"
awk -F, 'NR==3 { for (k = 4; k <= 13; k += 3) if ($k !~ /^-?[0-9]/) exit 1; ok = 1 } END { exit !ok }' \
  "$csv" || fail "the Delta terms' orders are not numbers"
column() { # NAME: its index in the header
  awk -F, -v n="$1" 'NR == 1 { for (k = 1; k <= NF; k++) if ($k == n) { print k; exit } }' "$csv"
}
for q in Cd_p Cd_v Cd Cl; do
  for prefix in "" order_ richardson_; do
    test -n "$(column "${prefix}cylinder:$q")" || fail "no column ${prefix}cylinder:$q"
  done
  k=$(column "cylinder:$q")
  for row in 2 3; do
    r=$(awk -F, -v row=$row 'NR == row { print $1 }' "$csv")
    mean=$(awk -F, -v row=$row -v k="$k" 'NR == row { print $k }' "$csv")
    want=$(json_value "$work/D_over_dx_$r/summary.json" "force_statistics.bodies.cylinder.$q.mean") ||
      fail "no $q mean in D_over_dx_$r/summary.json"
    awk -v a="$mean" -v b="$want" 'BEGIN { d = a - b; if (d < 0) d = -d
      s = b < 0 ? -b : b; exit !(d <= 1e-5 * s + 1e-12) }' ||
      fail "cylinder:$q at D/dx = $r: $mean in convergence.csv, $want in summary.json"
  done
done
grep -q "cylinder:Cd_v: " "$work/convergence.log" || fail "no line for cylinder:Cd_v on stderr"
echo "convergence.csv: the force means are the runs' own"
