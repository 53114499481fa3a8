#!/usr/bin/env bash
# The mutants' list against the tree: every mutant names a file that is there and a line
# ("- TEXT") that the file holds, so that run_mutants.sh can apply each one after code
# has moved. Prints the ones that cannot be applied.
# Usage: check_list.sh REPOSITORY_ROOT
set -euo pipefail
root=$1
list=$root/tests/mutants/mutants.txt
bad=0
count=0
name="" file=""
while IFS= read -r line; do
  case $line in
  "== "*) name=${line#== } ;;
  "file: "*) file=${line#file: } ;;
  "- "*)
    count=$((count + 1))
    if [ ! -f "$root/$file" ]; then
      echo "$name: $file is not there"
      bad=1
    elif ! grep -qF -- "${line#- }" "$root/$file"; then
      echo "$name: $file does not hold: ${line#- }"
      bad=1
    fi
    ;;
  esac
done <"$list"
echo "$count mutants checked"
test "$count" -gt 0 || bad=1
exit $bad
