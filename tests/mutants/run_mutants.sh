#!/usr/bin/env bash
# Breaks the production code one line at a time and runs the tests that ought to notice:
# each mutant of mutants.txt is applied to a copy of the tree, built, and the ctest tests
# it names are run. A mutant is killed when a test fails, survives when they all pass
# (a hole in the tests, or a mutant that changes nothing), and is reported apart when it
# does not build. Not part of the suite: a full pass takes an hour or more.
# Usage: tests/mutants/run_mutants.sh [--work DIR | --in-place] [NAME...]
#   NAME: only the mutants whose names contain it. The copy and its build are kept in
#   DIR (default build-mutants/) and reused, so a second pass builds incrementally.
#   --in-place: mutate the working tree itself and use its build/ (no copy to build
#   first); each file is put back after its mutant, and the script refuses to start
#   while a file it would mutate has uncommitted changes.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
work=$root/build-mutants
in_place=0
if [ "${1:-}" = "--work" ]; then
  work=$2
  shift 2
elif [ "${1:-}" = "--in-place" ]; then
  in_place=1
  shift
fi
jobs=$(nproc 2>/dev/null || echo 2)
if [ $in_place -eq 1 ]; then
  copy=$root
  mkdir -p "$root/build"
  scratch=$(mktemp -d)
  files=$(sed -n 's/^file: //p' "$here/mutants.txt" | sort -u)
  # shellcheck disable=SC2086 # one path a word
  if ! (cd "$root" && git diff --quiet HEAD -- $files); then
    echo "run_mutants: --in-place needs the mutated files as committed" >&2
    exit 1
  fi
  build=$root/build
else
  copy=$work/tree
  scratch=$work
  build=$work/build
  mkdir -p "$copy"
  # The tracked files as they are in the working tree, into the copy (unchanged files
  # keep their times, so the build stays incremental).
  (cd "$root" && git ls-files -z | tar --null -cf - -T -) | tar -C "$copy" -xf - --keep-newer-files 2>/dev/null ||
    (cd "$root" && git ls-files -z | tar --null -cf - -T -) | tar -C "$copy" -xf -
fi
active='' # the file under a mutant, put back (and rebuilt next time) if the script stops
trap 'test -z "$active" || { cp -p "$scratch/original" "$active"; touch "$active"; }
      [ $in_place -eq 0 ] || rm -rf "$scratch"' EXIT
cmake -S "$copy" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j "$jobs" >"$scratch/build.log" 2>&1 || {
  echo "run_mutants: the unmutated copy does not build (see $scratch/build.log)" >&2
  exit 1
}

killed=0 survived=0 broken=0
survivors=()
name='' file='' tests='' old='' new=''
run_one() {
  [ -n "$name" ] || return 0
  if [ $# -gt 0 ]; then
    local match=0 want
    for want in "$@"; do [[ $name == *"$want"* ]] && match=1; done
    [ $match -eq 1 ] || return 0
  fi
  local target=$copy/$file
  test -f "$target" || { echo "run_mutants: $name: no file $file" >&2; exit 1; }
  cp -p "$target" "$scratch/original"
  active=$target
  if ! OLD=$old NEW=$new perl -0pi -e '$n = s/\Q$ENV{OLD}\E/$ENV{NEW}/; END { exit($n ? 0 : 3) }' "$target"; then
    cp -p "$scratch/original" "$target"
    echo "run_mutants: $name: the line '$old' is not in $file" >&2
    exit 1
  fi
  local verdict
  if ! cmake --build "$build" -j "$jobs" >"$scratch/mutant.log" 2>&1 </dev/null; then
    verdict="does not build"
    broken=$((broken + 1))
  elif ctest --test-dir "$build" -R "$tests" -j "$jobs" >"$scratch/mutant.log" 2>&1 </dev/null; then
    if grep -q "No tests were found" "$scratch/mutant.log"; then
      echo "run_mutants: $name: no test matches '$tests'" >&2
      exit 1
    fi
    verdict="SURVIVED"
    survived=$((survived + 1))
    survivors+=("$name")
  else
    verdict="killed ($(grep -c 'Failed\|\*\*\*Exception\|Timeout' "$scratch/mutant.log" || true) failing)"
    killed=$((killed + 1))
  fi
  cp -p "$scratch/original" "$target"
  touch "$target"
  active=''
  printf '%-60s %s\n' "$name" "$verdict"
}
# The list on its own descriptor: the builds and tests must not read it from stdin.
while IFS= read -r line <&3 || [ -n "$line" ]; do
  case $line in
  '== '*)
    run_one "$@"
    name=${line#== }
    file='' tests='' old='' new=''
    ;;
  'file: '*) file=${line#file: } ;;
  'tests: '*) tests=${line#tests: } ;;
  '- '*) old=${line#- } ;;
  '+ '*) new=${line#+ } ;;
  esac
done 3<"$here/mutants.txt"
run_one "$@"
cmake --build "$build" -j "$jobs" >/dev/null 2>&1 || true # back to the unmutated build
echo "killed $killed, survived $survived, did not build $broken"
for s in "${survivors[@]}"; do echo "  survived: $s"; done
