#!/bin/bash
# A body run with the solver's defaults (the case names neither a shifting law nor a
# background pressure) holds its fluid: the run finishes, no fluid particle is ever
# deeper than 0.5 dx below the body's surface at a ledger sample, and no mirror node
# is left without fluid (no void opens beside a body).
# With DEEPEST_BELOW set (in dx), no particle deeper than that instead of 0.5 dx.
# With DRAG_NOISE_BELOW set (a fraction), also the first body's pressure-drag noise
# (drag_noise.awk: about its mean over 0.5 D/U, over tU/D in [2, 5]) must be below it.
# Usage: [DEEPEST_BELOW=D] [DRAG_NOISE_BELOW=F] solids_hold.sh DELTASPH CASE.toml WORK_DIR [--set KEY=VALUE]...
# A case naming the paper's scheme has those lines taken out first (into
# WORK_DIR/defaults.toml: such a case must not name files relative to itself).
source "$(dirname "$0")/common.sh" "$@"
shift 3
run_case=$case
if grep -q '^p_background\|^shifting = \|^corner_continuity = \|^wall_transport = ' "$case"; then
  run_case=$work/defaults.toml
  grep -v '^p_background\|^shifting = \|^corner_continuity = \|^wall_transport = ' "$case" > "$run_case"
fi
"$app" run "$run_case" --out "$work/run" --set render.enabled=false \
  --set time.vtu_every=0 --set time.checkpoint_every=0 "$@" 2> "$work/run.log" ||
  fail "the run failed: $(tail -n 3 "$work/run.log")"
summary=$(tr -d ' \n' < "$work/run/summary.json")
value() { echo "$summary" | grep -o "\"$1\":[^,}]*" | head -n 1 | cut -d: -f2; }
echo "status $(value status), deepest $(value deepest_below_surface_dx) dx," \
  "grazing samples $(value grazing_samples), entry episodes $(value entry_episodes)," \
  "mirror nodes without fluid $(value mirror_nodes_without_fluid)," \
  "velocity noise $(value rms_over_U) U"
grep -q "^shifting = 'delta_plus'" "$work/run/case.toml" || fail "the run did not use delta_plus"
grep -q '^# p_background: not given; the default' "$work/run/case.toml" ||
  fail "the run did not use the default background pressure"
test "$(value status)" = '"finished"' || fail "the run did not finish"
awk -v d="$(value deepest_below_surface_dx)" -v limit="${DEEPEST_BELOW:-0.5}" 'BEGIN { exit !(d < limit) }' ||
  fail "a particle got $(value deepest_below_surface_dx) dx deep into the body"
test "$(value mirror_nodes_without_fluid)" -eq 0 || fail "mirror nodes without fluid"
if [ -n "${DRAG_NOISE_BELOW:-}" ]; then
  body=$(head -n 1 "$work/run/forces.csv" | cut -d, -f2 | cut -d: -f1)
  noise=$(awk -F, -v body="$body" -v t0=2 -v t1=5 -v width=0.5 -f "$(dirname "$0")/drag_noise.awk" \
    "$work/run/forces.csv")
  echo "pressure-drag noise of $body over tU/D in [2, 5]: $noise of its mean"
  awk -v n="$noise" -v limit="$DRAG_NOISE_BELOW" 'BEGIN { exit !(n < limit) }' ||
    fail "the pressure-drag noise $noise is not below $DRAG_NOISE_BELOW"
fi
