# Shared set-up of the shell tests of tools/ that drive the starling binary (source it):
#   . "$(dirname "$0")/harness.sh" "$@"   with the test's arguments STARLING SOURCE_DIR
# sets bin and src, skips (exit 77) without sqlite3, makes $tmp (removed on exit), enters the
# source tree, and defines `check NAME CONDITION` (prints ok/FAIL, counts failures) and
# `harness_end` (exit 1 naming the failures, else "all checks passed").
bin=${1:?usage: $(basename "$0") STARLING SOURCE_DIR}
src=${2:?usage: $(basename "$0") STARLING SOURCE_DIR}
command -v sqlite3 > /dev/null || { echo "skipped: sqlite3 is not installed"; exit 77; }
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$src" || exit 1
failures=0
check() { if eval "$2"; then echo "ok: $1"; else echo "FAIL: $1"; failures=$((failures + 1)); fi; }
harness_end() {
  [ "$failures" -eq 0 ] || { echo "$failures check(s) failed"; exit 1; }
  echo "all checks passed"
}
