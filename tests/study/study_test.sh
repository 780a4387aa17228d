#!/usr/bin/env bash
# `takt study` end to end: the built-in study with its default budget, the report's links and
# headline numbers; a reduced copy of examples/study.toml rerun from its effective study.toml gives
# the same results (bad study files: tests/cli/bad_inputs_test.sh).
set -u
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

budgets=${STUDY_BUDGETS:-default reduced rerun}

# The built-in default, as `scripts/demo` runs it.
if [[ " $budgets " == *" default "* ]]; then
  if "$TAKT" study --out "$work/default" 2>"$work/log"; then
    python3 "$HERE/check_report.py" "$work/default" || fail "default study report"
  else
    fail "default study: $(tail -n 1 "$work/log")"
  fi
  grep -q "^study: design linear" "$work/log" || fail "no progress on stderr"
else
  echo "study: the default budget is not run in this build (STUDY_BUDGETS=$budgets)"
fi

# A reduced budget (always), rerun from the study.toml the report wrote: the same numbers.
sed -e 's/^population = .*/population = 24/' -e 's/^generations = .*/generations = 30/' \
  "$EXAMPLES/study.toml" >"$work/reduced.toml"
"$TAKT" study "$work/reduced.toml" --out "$work/reduced" --no-plots 2>"$work/log" || fail "reduced: $(tail -n 1 "$work/log")"
if [[ " $budgets " == *" rerun "* ]]; then
  "$TAKT" study "$work/reduced/study.toml" --out "$work/rerun" --no-plots 2>"$work/log" || fail "rerun: $(tail -n 1 "$work/log")"
  strip() { grep -v '"wall_time"' "$1"; }
  [ "$(strip "$work/reduced/summary.json")" = "$(strip "$work/rerun/summary.json")" ] ||
    fail "the effective study.toml does not reproduce the study"
  cmp -s "$work/reduced/study.toml" "$work/rerun/study.toml" || fail "study.toml does not round-trip"
  for t in "$work"/reduced/tables/*.csv; do
    cmp -s "$t" "$work/rerun/tables/$(basename "$t")" || fail "rerun differs: tables/$(basename "$t")"
  done
fi
[ -e "$work/reduced/figures/pareto-linear.csv" ] && [ ! -e "$work/reduced/figures/pareto-linear.svg" ] ||
  fail "--no-plots: figure data missing or figures rendered"

echo "study: $failures failed"
[ "$failures" -eq 0 ]
