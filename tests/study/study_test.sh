#!/usr/bin/env bash
# `takt study` end to end, on the study that run_study.sh wrote to REPORT: the report's links and
# headline numbers (check_report.py), its progress on stderr, and (RERUN=1) the same results when rerun
# from the effective study.toml it wrote, with --no-plots writing figure data but no figure. The
# built-in default budget is checked by scripts/check-figures (CI); bad study files by bad_inputs_test.sh.
set -u
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

[ -f "$REPORT/summary.json" ] || { echo "FAIL: no study in $REPORT (the study.reduced test writes it)"; exit 1; }
python3 "$HERE/check_report.py" "$REPORT" || fail "study report"
grep -q "^study: design linear" "$REPORT.log" || fail "no progress on stderr"

if [ "${RERUN:-0}" = 1 ]; then
  "$TAKT" study "$REPORT/study.toml" --out "$work/rerun" --no-plots >/dev/null 2>"$work/log" || fail "rerun: $(tail -n 1 "$work/log")"
  strip() { grep -v '"wall_time"' "$1"; }
  [ "$(strip "$REPORT/summary.json")" = "$(strip "$work/rerun/summary.json")" ] ||
    fail "the effective study.toml does not reproduce the study"
  cmp -s "$REPORT/study.toml" "$work/rerun/study.toml" || fail "study.toml does not round-trip"
  for t in "$REPORT"/tables/*.csv; do
    cmp -s "$t" "$work/rerun/tables/$(basename "$t")" || fail "rerun differs: tables/$(basename "$t")"
  done
  [ -e "$work/rerun/figures/pareto-linear.csv" ] && [ ! -e "$work/rerun/figures/pareto-linear.svg" ] ||
    fail "--no-plots: figure data missing or figures rendered"
  [ -e "$REPORT/figures/pareto-linear.svg" ] || fail "the report without --no-plots has no figures"
fi

echo "study: $failures failed"
[ "$failures" -eq 0 ]
