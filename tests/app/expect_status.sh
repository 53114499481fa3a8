#!/bin/sh
# Runs COMMAND, prints what it wrote to stdout and stderr, and succeeds only if it
# exited with exactly STATUS and that output matches the extended regular expression
# REGEX. The output is matched as one string (grep -z), so `.*` spans lines as it did in
# CMake's PASS_REGULAR_EXPRESSION; unlike that property, the exit status counts.
# Usage: expect_status.sh STATUS REGEX -- COMMAND [ARGUMENT]...
set -u
if [ $# -lt 4 ] || [ "$3" != "--" ]; then
  echo "usage: expect_status.sh STATUS REGEX -- COMMAND [ARGUMENT]..." >&2
  exit 2
fi
expected=$1
regex=$2
shift 3
case $expected in
  '' | *[!0-9]*)
    echo "expect_status.sh: the status '$expected' is not a number" >&2
    exit 2
    ;;
esac

log=$(mktemp) || exit 2
trap 'rm -f "$log"' EXIT
status=0
"$@" >"$log" 2>&1 || status=$?
cat "$log"

ok=0
if [ "$status" -ne "$expected" ]; then
  echo "FAILED: exit status $status, expected $expected"
  ok=1
fi
if ! grep -Ezq -- "$regex" "$log"; then
  echo "FAILED: the output does not match the regular expression: $regex"
  ok=1
fi
exit $ok
