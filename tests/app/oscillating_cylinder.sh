#!/usr/bin/env bash
# The shipped in-line oscillating cylinder (cases/cylinder_oscillating.toml: KC = 5,
# Re = 100, D/dx = 16, to t = 20 s): Morison's inertia coefficient Ci over its last two
# periods, from summary.json, within 5 % of Dütsch et al. (1998)'s 1.45 (their Morison
# fit as later studies of the case quote it, Cd 2.09 with it; the paper itself is not in
# this project's library) and of the linear theory's 1 + 4 (pi beta)^(-1/2) +
# (pi beta)^(-3/2) = 1.507 at beta = Re / KC = 20 (Wang 1968: the added mass 1 and the
# Stokes layer's share; for KC << 1, which Dütsch's 1.45 at KC = 5 is within 4 % of). `deltasph analyse` over the same
# window gives the same coefficients. Measured (2026-12-23): Ci 1.474 (+1.7 %, -2.2 %),
# Cd 2.413 (Dütsch 2.09: +15 %, not asserted: 2.294 at D/dx = 24, 2.230 at 32, order 0.76).
# Usage: oscillating_cylinder.sh DELTASPH CASE.toml WORK_DIR
# shellcheck source=common.sh
source "$(dirname "$0")/common.sh" "$@"
# shellcheck source=json_value.sh
source "$(dirname "$0")/json_value.sh"
"$app" run "$case" --set render.enabled=false --set time.vtu_every=0 --out "$work/run" \
  >"$work/run.out" 2>"$work/run.log" || fail "the run: $(tail -n 3 "$work/run.log")"
path=force_statistics.bodies.cylinder.morison
ci=$(json_value "$work/run/summary.json" $path.Ci) || fail "no $path.Ci in summary.json"
cd=$(json_value "$work/run/summary.json" $path.Cd) || fail "no $path.Cd in summary.json"
for ref in 1.45 1.507; do
  awk -v ci="$ci" -v cd="$cd" -v ref="$ref" 'BEGIN {
    printf "Ci %.4f against %.4f: %+.2f %% (Cd %.4f)\n", ci, ref, 100 * (ci - ref) / ref, cd
    exit !((ci - ref) * (ci - ref) <= (0.05 * ref) * (0.05 * ref)) }' ||
    fail "Ci $ci is not within 5 % of $ref"
done
"$app" analyse "$work/run" --window 10,20 >"$work/analyse.out" ||
  fail "analyse: $(tail -n 3 "$work/analyse.out")"
again=$(json_value "$work/run/analysis.json" $path.Ci) || fail "no $path.Ci in analysis.json"
test "$again" = "$ci" || fail "analyse gives Ci $again, the run $ci"
echo "passed"
