#!/usr/bin/env bash
# The cell commands end to end on examples/cell.toml (docs/cell-spec.md): a transfer's files and their
# read-back, its rows checked against the rules by a separate reader, a cycle's bookkeeping, the path
# on the arm, and bad options. Needs TAKT, EXAMPLES and HERE (this folder) in the environment.
set -u
failures=0
checks=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
check() { checks=$((checks + 1)); }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cell="$EXAMPLES/cell.toml"
quick=(--population 12 --generations 30 --threads 2)
json() { python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(eval(sys.argv[2]))" "$@"; }

check
if "$TAKT" transfer "$cell" --from chamber --to foup --out "$work/t" "${quick[@]}" 2>"$work/err"; then
  for f in summary.json trajectory.csv transfer.toml; do [ -s "$work/t/$f" ] || fail "transfer: no $f"; done
  for key in transfer_time sequential_time saving_percent travel_time settling_time min_slip_margin \
             peak_wafer_acceleration keep_out_ok retract_radius; do
    grep -q "\"$key\":" "$work/t/summary.json" || fail "transfer: no key $key"
  done
  [ "$(json "$work/t/summary.json" "d['keep_out_ok']")" = True ] || fail "transfer: keep-out broken"
  [ "$(json "$work/t/summary.json" "d['saving_percent'] >= 15 and d['min_slip_margin'] >= 1.2")" = True ] ||
    fail "transfer: saving or margin $(json "$work/t/summary.json" "(d['saving_percent'], d['min_slip_margin'])")"
  python3 "$HERE/check_transfer.py" "$cell" "$work/t/trajectory.csv" chamber foup >"$work/check" ||
    fail "transfer rows: $(cat "$work/check")"
  # The path file reads back with the same figures, and samples to the same rows.
  "$TAKT" evaluate "$work/t/transfer.toml" >"$work/back.json" || fail "evaluate transfer.toml"
  [ "$(json "$work/back.json" "d['travel_time']")" = "$(json "$work/t/summary.json" "d['transfer_time']")" ] ||
    fail "transfer.toml evaluates to another time"
  [ "$(json "$work/back.json" "d['min_slip_margin']")" = "$(json "$work/t/summary.json" "d['min_slip_margin']")" ] ||
    fail "transfer.toml evaluates to another margin"
  "$TAKT" sample "$work/t/transfer.toml" --rate 10000 --out "$work/back.csv" || fail "sample transfer.toml"
  cmp -s "$work/back.csv" "$work/t/trajectory.csv" || fail "sample transfer.toml: other rows than trajectory.csv"
  "$TAKT" simulate "$work/t/transfer.toml" --cell "$cell" >"$work/sim.json" || fail "simulate --cell"
  [ "$(json "$work/sim.json" "abs(d['travel_time'] - $(json "$work/t/summary.json" "d['transfer_time']")) < 1e-12")" = True ] ||
    fail "simulate --cell: travel_time"
  # The checker refuses rows that break a rule: θ turning while the blade is still in the chamber.
  awk -F, 'BEGIN { OFS = "," } NR > 1 && NR < 50 { $3 = 3.2 } { print }' "$work/t/trajectory.csv" >"$work/bad.csv"
  python3 "$HERE/check_transfer.py" "$cell" "$work/bad.csv" chamber foup >/dev/null &&
    fail "check_transfer.py accepts θ moving inside the chamber"
else
  fail "transfer: $(cat "$work/err")"
fi

check
if "$TAKT" cycle "$cell" --route foup,aligner,foup --out "$work/c" "${quick[@]}" 2>"$work/err"; then
  [ -s "$work/c/cycle.csv" ] || fail "cycle: no cycle.csv"
  [ "$(json "$work/c/cycle.json" "abs(d['wafers_per_hour'] - 3600 / d['cycle_time']) < 1e-9")" = True ] ||
    fail "cycle: wafers_per_hour"
  [ "$(json "$work/c/cycle.json" "abs(sum(l['transfer_time'] for l in d['legs']) - d['robot_cycle_time']) < 1e-9")" = True ] ||
    fail "cycle: the legs do not sum to robot_cycle_time"
  [ "$(json "$work/c/cycle.json" "[(l['from'], l['to'], l['loaded']) for l in d['legs']]")" = \
    "[('aligner', 'foup', True), ('foup', 'foup', False), ('foup', 'aligner', True), ('aligner', 'aligner', False)]" ] ||
    fail "cycle: legs $(json "$work/c/cycle.json" "[(l['from'], l['to']) for l in d['legs']]")"
else
  fail "cycle: $(cat "$work/err")"
fi

# Bad options name the option, exit 2, and write nothing.
for args in "transfer --from foup --to nowhere" "transfer --from foup --to foup" \
            "cycle --route foup" "cycle --route foup,attic" "transfer --from foup --to aligner --population 10"; do
  check
  read -r command rest <<<"$args"
  # shellcheck disable=SC2086
  "$TAKT" $command "$cell" $rest --out "$work/bad" 2>"$work/err"
  [ $? -eq 2 ] && grep -q '^error: .*--' "$work/err" && [ ! -e "$work/bad" ] || fail "$args: $(cat "$work/err")"
done
check
"$TAKT" simulate "$EXAMPLES/cubic_linear.toml" --cell "$cell" 2>"$work/err"
[ $? -eq 2 ] && grep -q 'with --cell' "$work/err" || fail "simulate --cell on a profile: $(cat "$work/err")"

echo "$((checks - failures)) passed, $failures failed"
[ "$failures" -eq 0 ]
