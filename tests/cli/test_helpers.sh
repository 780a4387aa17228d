# Shared by the CLI tests (sourced): a scratch folder $work removed on exit, a failure count, and
# expect_error for a refused command.
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
expect_error() {  # expect_error WHAT PATTERN COMMAND...: exit 2 and one error line matching PATTERN
  local what=$1 pattern=$2
  shift 2
  "$@" >"$work/out" 2>"$work/err"
  local status=$?
  [ "$status" -eq 2 ] && [ "$(wc -l <"$work/err")" -eq 1 ] && grep -q -e "$pattern" "$work/err" ||
    fail "$what: exit $status, '$(cat "$work/err")'"
  [ -s "$work/out" ] && fail "$what: printed output"
}
