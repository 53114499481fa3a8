#!/usr/bin/env bash
# Outputs read back by column name against answers that physics fixes, not the code:
# - a uniform stream (0.3, -0.2) m/s through a box periodic both ways: every probe row of
#   probes.csv reads u = 0.3, v = -0.2 and p = p_background = 0.5 Pa (to 1e-9), and so
#   does probes.h5 (its columns by their names, to the 6 digits h5dump prints); every row
#   of ledger.csv reads E_K = rho A |u|^2 / 2 = 0.065 J/m, E_C = 0, P_V = 0 and Q_V = 0
#   (to 1e-9);
# - a square held still in fluid at rest at p_b = 2 Pa (no gravity): every node of
#   surface/*.csv reads Cp = 0 and Cf = 0 and forces.csv's coefficients are 0 (to 1e-9):
#   Cp is of p - p_b;
# - a square of side 1 m held still under gravity g = 1 from a hydrostatic start: its
#   surface file at t = 0 integrates (surface_force.awk) to Archimedes' buoyancy, Cl_p =
#   rho g A / (q L) = 2 and Cd_p = 0 (to 1e-9: the hydrostatic pressure is linear, which
#   the surface reading takes exactly), and its body/*.vtu at t = 0 reads Cp = 2 (3 - y)
#   (the hydrostatic pressure over q, H = 3 m) and Cf = 0 at every node (to 1e-9, read
#   with VTK by VTU_ROWS); forces.csv's mean lift over the analysis window
#   within 3 % of 2 (eq. (12)'s sums, the tank's sound ringing about it; measured +0.7 %),
#   its drag within 0.02 of 0; summary.json's means and extremes those of forces.csv's rows
#   in its window, by arithmetic, and analysis.json's those of another window's;
# - analyse over a window holding fewer than four force samples exits 1 saying so.
# Usage: known_answers.sh DELTASPH CASES_DIR WORK_DIR [VTU_ROWS]
# shellcheck source=common.sh
source "$(dirname "$0")/common.sh" "$@"
# shellcheck source=json_value.sh
source "$(dirname "$0")/json_value.sh"
cases=$case
data="$(dirname "$0")/data"
# column FILE NAME: the index of column NAME in the header of the CSV FILE.
column() {
  awk -F, -v n="$2" 'NR == 1 { for (k = 1; k <= NF; k++) if ($k == n) { print k; exit } }' "$1"
}
# near FILE NAME VALUE: every row's NAME within 1e-9 of VALUE (and at least one row).
near() {
  local k
  k=$(column "$1" "$2")
  test -n "$k" || fail "$1 has no column $2"
  awk -F, -v k="$k" -v want="$3" 'NR > 1 { d = $k - want; if (d < 0) d = -d
      if (!(d <= 1e-9)) { print "row " NR ": " $k; bad = 1; exit } ; rows++ }
    END { exit bad || !rows }' "$1" || fail "$1: $2 is not $3"
}

"$app" run "$data/uniform_stream.toml" --threads 1 --out "$work/stream" >/dev/null 2>"$work/stream.log" ||
  fail "uniform stream: $(tail -n 3 "$work/stream.log")"
near "$work/stream/probes.csv" u 0.3
near "$work/stream/probes.csv" v -0.2
near "$work/stream/probes.csv" p 0.5
near "$work/stream/ledger.csv" E_K 0.065
near "$work/stream/ledger.csv" E_C 0
near "$work/stream/ledger.csv" P_V 0
near "$work/stream/ledger.csv" Q_V 0
# probes.h5: the point's dataset, its columns named in the attribute `columns`.
names=$(h5dump -a /point/columns "$work/stream/probes.h5" | sed -n '/DATA {/,/}/p' |
  grep -o '"[a-z]\+' | tr -d '"' | tr '\n' ' ')
test "$names" = "t point x y u v p omega " || fail "probes.h5's columns are '$names'"
h5dump -d /point -y -w 1000 "$work/stream/probes.h5" | sed -n '/   DATA {/,/   }/p' | grep -E '^ *-?[0-9]' |
  awk -F', *' '{ rows++; if (($5 - 0.3)^2 > 1e-12 || ($6 + 0.2)^2 > 1e-12 || ($7 - 0.5)^2 > 1e-12) bad = 1 }
    END { exit bad || rows != 5 }' || fail "probes.h5 does not read the stream (u, v, p) = (0.3, -0.2, 0.5)"
# The point every 0.05 s over [0, 0.2] (5 rows), the line's 5 points every 0.1 s (15).
test "$(awk -F, 'NR > 1' "$work/stream/probes.csv" | wc -l)" -eq 20 ||
  fail "probes.csv has not the point's 5 rows and the line's 15"

"$app" run "$cases/square.toml" --threads 1 --set resolution.D_over_dx=8 --set body[0].motion.law=fixed \
  --set fluid.p_background=2 \
  --set time.end=0.5 --set time.vtu_every=0.25 --set render.enabled=false --out "$work/rest" \
  >"$work/rest.out" 2>"$work/rest.log" || fail "square at rest: $(tail -n 3 "$work/rest.log")"
for f in "$work"/rest/surface/square_*.csv; do
  near "$f" Cp 0
  near "$f" Cf 0
done
for q in Cd_p Cd_v Cl_p Cl_v; do
  near "$work/rest/forces.csv" "square:$q" 0
done

"$app" run "$data/square_gravity.toml" --threads 1 --set body[0].motion.law=fixed --set time.vtu_every=1 \
  --set render.enabled=false --out "$work/buoyant" >/dev/null 2>"$work/buoyant.log" ||
  fail "square under gravity: $(tail -n 3 "$work/buoyant.log")"
read -r cx_p cy_p _ _ area < <(awk -F, -v L=1 -f "$(dirname "$0")/surface_force.awk" "$work/buoyant/surface/square_000000.csv")
echo "square at rest under gravity, t = 0: the surface file's Fx_p/(qL) $cx_p, Fy_p/(qL) $cy_p (area $area m^2)"
awk -v x="$cx_p" -v y="$cy_p" -v a="$area" 'BEGIN { exit !(x * x < 1e-18 && (y - 2) * (y - 2) < 1e-18 && a > 0) }' ||
  fail "the surface file at t = 0 does not integrate to Archimedes' buoyancy: $cx_p, $cy_p"
if [ -n "${4:-}" ]; then
  nodes=0
  while read -r _ y _ _ _ _ _ _ cp cf; do
    read -r y cp cf < <(printf '%.17g %.17g %.17g\n' "$y" "$cp" "$cf")
    awk -v y="$y" -v cp="$cp" -v cf="$cf" 'BEGIN { d = cp - 2 * (3 - y); exit !(d * d < 1e-18 && cf * cf < 1e-18) }' ||
      fail "body_000000.vtu at y = $y: Cp $cp (2 (3 - y) = $(awk -v y="$y" 'BEGIN { print 2 * (3 - y) }')), Cf $cf"
    nodes=$((nodes + 1))
  done < <("$4" "$work/buoyant/body/body_000000.vtu" | tail -n +2)
  test $nodes -gt 8 || fail "body_000000.vtu has $nodes nodes"
  echo "body_000000.vtu: Cp = 2 (3 - y) and Cf = 0 at its $nodes nodes"
fi
summary=$work/buoyant/summary.json
t0=$(awk '/^ *[0-9]/ { sub(/,$/, "", $1); print $1; exit }' < <(sed -n '/"window_s"/,/]/p' "$summary"))
t1=$(awk '/^ *[0-9]/ { n++; if (n == 2) { print $1; exit } }' < <(sed -n '/"window_s"/,/]/p' "$summary"))
# window_rows T0 T1: the mean Cd and Cl of forces.csv's rows in [T0, T1], the extremes
# of Cl, and the rows' count.
window_rows() {
  awk -F, -v t0="$1" -v t1="$2" '
    NR == 1 { for (k = 1; k <= NF; k++) c[$k] = k; next }
    $1 >= t0 - 1e-12 && $1 <= t1 + 1e-12 {
      d = $c["square:Cd_p"] + $c["square:Cd_v"]; l = $c["square:Cl_p"] + $c["square:Cl_v"]
      sd += d; sl += l; n++
      if (n == 1 || l < lo) lo = l
      if (n == 1 || l > hi) hi = l }
    END { printf "%.17g %.17g %.17g %.17g %d\n", sd / n, sl / n, lo, hi, n }' "$work/buoyant/forces.csv"
}
# same_statistics FILE MEAN_CD MEAN_CL MIN_CL MAX_CL: FILE's force statistics are those.
same_statistics() {
  local pair key want got
  for pair in "Cd.mean $2" "Cl.mean $3" "Cl.min $4" "Cl.max $5"; do
    read -r key want <<<"$pair"
    got=$(json_value "$1" "force_statistics.bodies.square.$key")
    awk -v a="$got" -v b="$want" 'BEGIN { d = a - b; if (d < 0) d = -d; s = b < 0 ? -b : b
        exit !(d <= 1e-9 * s + 1e-12) }' || fail "$1: $key is $got, forces.csv's rows give $want"
  done
}
read -r mean_Cd mean_Cl min_Cl max_Cl rows < <(window_rows "$t0" "$t1")
echo "forces.csv over t in [$t0, $t1] ($rows rows): mean Cd $mean_Cd, mean Cl $mean_Cl"
awk -v d="$mean_Cd" -v l="$mean_Cl" 'BEGIN { exit !(d < 0.02 && d > -0.02 && l > 1.94 && l < 2.06) }' ||
  fail "the square's mean force is not Archimedes' buoyancy: Cd $mean_Cd, Cl $mean_Cl (2)"
test "$(json_value "$summary" force_statistics.samples)" -eq "$rows" || fail "summary.json's samples are not the window's rows"
same_statistics "$summary" "$mean_Cd" "$mean_Cl" "$min_Cl" "$max_Cl"
# analyse over another window: analysis.json's statistics those of that window's rows.
"$app" analyse "$work/buoyant" --window 1,2.5 >/dev/null || fail "analyse --window 1,2.5"
read -r mean_Cd mean_Cl min_Cl max_Cl rows < <(window_rows 1 2.5)
test "$(json_value "$work/buoyant/analysis.json" force_statistics.samples)" -eq "$rows" ||
  fail "analysis.json's samples are not the window's $rows rows"
same_statistics "$work/buoyant/analysis.json" "$mean_Cd" "$mean_Cl" "$min_Cl" "$max_Cl"

status=0
"$app" analyse "$work/rest" --window 0.3,0.5 >"$work/analyse.out" 2>&1 || status=$?
test $status -eq 1 || fail "analyse over a window of too few samples exited $status"
grep -q "no statistics: the window .* holds [0-9] force samples" "$work/analyse.out" ||
  fail "analyse did not say why: $(cat "$work/analyse.out")"
echo "probes, ledger, surface distributions, body frames, buoyancy, statistics and analyse's status as physics and arithmetic fix them"
