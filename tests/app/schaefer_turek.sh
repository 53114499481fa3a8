#!/usr/bin/env bash
# The shipped Schäfer-Turek 2D-1 case (steady, Re = 20) at D/dx = 10 and 20 against the
# benchmark's intervals (c_D 5.57-5.59, Delta p 0.1172-0.1176 Pa, L_a 0.0842-0.0852 m),
# read from summary.json's force_statistics and probe_readings over t in [7, 8] s: c_D
# within 3 % of 5.58 at both; c_D's and Delta p's errors fall with dx at about first order
# or better, and their Richardson extrapolations from the two land on the benchmark: an
# error falling at an order between 1 and 2 puts the limit between 2 f20 - f10 and
# f20 + (f20 - f10) / 3, and the benchmark must lie within the tolerance of that interval.
# Measured (2026-12-24, the defaults, the cells split at the outline): c_D 5.649 and 5.618
# (+1.2 %, +0.7 %), interval [5.586, 5.607] (+0.1 %, +0.5 %); Delta p 0.0969 and 0.1125
# (-17.5 %, -4.2 %: the error falls 4.2 times, order 2.1), interval [0.1177, 0.1281], the
# benchmark 0.3 % below it; L_a 0.0813 and 0.0826 m (-4.0 %, -2.4 %), guarded within 7 %
# (the benchmark's 0.0847). With whole cells (2026-12-22): c_D 5.665 and 5.624, Delta p
# 0.0959 and 0.1091, L_a 0.0808 and 0.0803; first-order Richardson alone gave Delta p
# 0.1223 (+4.2 %) then and 0.1281 (+9.1 %) split, where the error falls at second order.
# With u0m (the paper's) c_D is 4.69 and 5.15 (-16 %, -7.7 %).
# Usage: schaefer_turek.sh DELTASPH CASES_DIR WORK_DIR
# shellcheck source=common.sh
source "$(dirname "$0")/common.sh" "$@"
# shellcheck source=json_value.sh
source "$(dirname "$0")/json_value.sh"
cases=$case
for r in 10 20; do
  "$app" run "$cases/schaefer_turek_2d1.toml" --set resolution.D_over_dx=$r --set time.end=8 \
    --set 'analysis.window=[7,8]' --set render.enabled=false --set time.vtu_every=0 \
    --out "$work/st_$r" >"$work/st_$r.out" 2>"$work/st_$r.log" ||
    fail "D/dx = $r: $(tail -n 3 "$work/st_$r.log")"
done
figure() { # RESOLUTION PATH
  json_value "$work/st_$1/summary.json" "$2" || fail "no $2 in $work/st_$1/summary.json"
}
# NAME PATH REFERENCE TOLERANCE: the error at 20 at most 0.6 of that at 10 (first order:
# 0.5), and REFERENCE within TOLERANCE of the interval between the Richardson
# extrapolations at first order, 2 f20 - f10, and at second, f20 + (f20 - f10) / 3.
converges() {
  local f10 f20
  f10=$(figure 10 "$2")
  f20=$(figure 20 "$2")
  awk -v n="$1" -v a="$f10" -v b="$f20" -v ref="$3" -v tol="$4" 'BEGIN {
    e10 = a - ref; e20 = b - ref; rich = 2 * b - a; rich2 = b + (b - a) / 3
    lo = rich < rich2 ? rich : rich2; hi = rich < rich2 ? rich2 : rich
    off = ref < lo ? lo - ref : (ref > hi ? ref - hi : 0)
    printf "%s: %.5g at D/dx = 10, %.5g at 20 (reference %.5g; errors %+.2f %%, %+.2f %%), " \
           "Richardson %.5g (%+.2f %%) at first order, %.5g (%+.2f %%) at second\n", n, a, b,
           ref, 100 * e10 / ref, 100 * e20 / ref, rich, 100 * (rich - ref) / ref, rich2,
           100 * (rich2 - ref) / ref
    if (!(e20 * e20 <= 0.36 * e10 * e10)) { print "FAILED: " n "'"'"'s error does not halve"; exit 1 }
    if (!(off <= tol * ref)) {
      print "FAILED: " n "'"'"'s Richardson interval is off the benchmark"; exit 1 }
  }' || exit 1
}
# NAME PATH REFERENCE TOLERANCE: the figure within TOLERANCE of REFERENCE at both.
within() {
  local r f
  for r in 10 20; do
    f=$(figure $r "$2")
    awk -v n="$1" -v r=$r -v f="$f" -v ref="$3" -v tol="$4" 'BEGIN {
      printf "%s at D/dx = %d: %.5g, %+.2f %% off %.5g (allowed %g %%)\n", n, r, f,
             100 * (f - ref) / ref, ref, 100 * tol
      exit !((f - ref) * (f - ref) <= (tol * ref) * (tol * ref)) }' ||
      fail "$1 at D/dx = $r is not within $4 of $3"
  done
}
within "c_D" force_statistics.bodies.cylinder.Cd.mean 5.58 0.03
within "L_a" probe_readings.recirculation.length_m 0.0847 0.07
converges "c_D" force_statistics.bodies.cylinder.Cd.mean 5.58 0.03
converges "Delta p" probe_readings.pressure_difference.Pa.mean 0.1174 0.05
balance=$(figure 20 final_relative_balance_residual)
awk -v b="$balance" 'BEGIN { exit !(b < 1e-5) }' || fail "the balance residual $balance"
