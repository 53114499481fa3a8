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
