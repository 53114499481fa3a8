#!/usr/bin/env bash
# A refactoring's guard: two builds of `deltasph` write the same files on the shipped
# cases, short: the new one in one process and on 3 ranks against the old one in one
# process (ledger, forces, probes, surface files,
# checkpoints and pictures byte for byte, the particle frames' arrays value for value as
# VTK reads them back, summary.json's figures). Run it with the build before a change
# and the build after it; it is not a test of the physics. The old build's runs stay in
# WORK_DIR and are reused by the next call.
# Every shipped case (cases/*.toml) and the square under gravity of the tests.
# Usage: same_outputs.sh OLD_DELTASPH NEW_DELTASPH WORK_DIR MPIEXEC VTU_ROWS
set -Eeuo pipefail
old=$1
new=$2
work=$3
mpiexec=$4
vtu_rows=$5
here=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$work"
rm -rf "$work"/*_new "$work"/*_new.log # the old build's runs are kept and reused
fail() {
  echo "FAILED: $*"
  exit 1
}
# shellcheck source=../tests/app/run_files.sh
source "$here/tests/app/run_files.sh"
export OMP_NUM_THREADS=1
short=(--set time.vtu_every=0.1 --set time.png_every=0.2 --set time.checkpoint_every=0.2
  --set 'render.size=[200,100]' --threads 1)
cases=(
  "cylinder|$here/cases/cylinder.toml --set resolution.D_over_dx=10 --set time.end=0.5"
  "square_gravity|$here/tests/app/data/square_gravity.toml --set time.end=0.3"
  "ellipse|$here/cases/ellipse.toml --set resolution.D_over_dx=10 --set time.end=0.3"
  "naca0012|$here/cases/naca0012.toml --set resolution.D_over_dx=10 --set time.end=0.3"
  "taylor_green|$here/cases/taylor_green.toml --set time.end=0.2"
  "schaefer_turek_2d1|$here/cases/schaefer_turek_2d1.toml --set resolution.D_over_dx=8 --set time.end=0.4"
  "schaefer_turek_2d2|$here/cases/schaefer_turek_2d2.toml --set resolution.D_over_dx=8 --set time.end=0.3"
  "square|$here/cases/square.toml --set resolution.D_over_dx=10 --set time.end=0.3"
  "square_prism|$here/cases/square_prism.toml --set resolution.D_over_dx=10 --set time.end=0.3"
  "cylinder_strouhal|$here/cases/cylinder_strouhal.toml --set resolution.D_over_dx=8 --set time.end=0.3"
  "cylinder_wake|$here/cases/cylinder_wake.toml --set resolution.D_over_dx=8 --set time.end=0.3"
  "hydrostatic|$here/cases/hydrostatic.toml --set time.end=0.2"
  "poiseuille|$here/cases/poiseuille.toml --set time.end=0.4"
)
for entry in "${cases[@]}"; do
  name=${entry%%|*}
  read -r -a args <<<"${entry#*|}"
  # The old build in one process; the new one in one process and on 3 ranks, each
  # compared with the old one process.
  for run in 1_old 1_new 3_new; do
    out="$work/${name}_$run"
    binary=$new
    [[ $run == *old ]] && binary=$old
    [[ $run == *old && -f $out/summary.json ]] && continue
    launch=()
    [[ $run == 3* ]] && launch=("$mpiexec" --oversubscribe --allow-run-as-root -np 3)
    "${launch[@]}" "$binary" run "${args[@]}" "${short[@]}" --out "$out" >"$out.log" 2>&1 ||
      fail "$name, $run: $(tail -n 3 "$out.log")"
  done
  same_files "$work/${name}_1_old" "$work/${name}_1_new" '^$' 5
  same_files "$work/${name}_1_old" "$work/${name}_3_new" '^$' 5
done
echo "same outputs: ${#cases[@]} cases on 1 and 3 ranks"
