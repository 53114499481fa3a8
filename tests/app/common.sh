# Sourced by the end-to-end scripts of tests/app: strict mode, their three arguments, a
# fresh work folder, fail(), and a trap that names any command failing where no check
# expects it (set -e, in functions too: -E). The exit status decides: 0 passed, 1 failed.
# Usage, first line of a script: source "$(dirname "$0")/common.sh" "$@"
#   with the script's arguments DELTASPH CASE.toml WORK_DIR
set -Eeuo pipefail
app=$1
case=$2
work=$3
rm -rf "$work"
mkdir -p "$work"
fail() {
  echo "FAILED: $*"
  exit 1
}
trap 'echo "FAILED: line $LINENO: exit status $? of: $BASH_COMMAND"' ERR
# Waits for the run in the background (PID, writing LOG) to write its first checkpoint
# into DIR/checkpoints, for at most SECONDS; fails if the run ends first.
# Usage: first_checkpoint DIR PID LOG SECONDS
first_checkpoint() {
  local waited=0
  while ! compgen -G "$1/checkpoints/checkpoint_[0-9]*.h5" >/dev/null; do
    kill -0 "$2" 2>/dev/null || fail "the run ended before its first checkpoint: $(tail -n 3 "$3")"
    sleep 0.1
    waited=$((waited + 1))
    test $waited -lt $(($4 * 10)) || fail "no checkpoint after $4 s"
  done
}
