#!/usr/bin/env bash
# Runs every example whose figures tests/data/figures.toml records, at the example's own budget, into
# OUT (replaced), and prints one NAME=RESULT.json per run for tests/figures/check_figures.py:
# each example design (`takt design`), the example cell's cycle and one transfer, the cluster tool's
# lots in both sequences, swap and swap-sequence cycle, the robot-bound cluster's auto cycle, and knot exports.
#   run_examples.sh OUT        (TAKT: the command; EXAMPLES: the examples folder)
set -euo pipefail
out=$(realpath -m "$1")
rm -rf "$out"
mkdir -p "$out"
cd "$EXAMPLES"  # the examples name their robot files relative to themselves
fail() { echo "FAIL: $1: $(tail -n 1 "$2")" >&2; exit 1; }

for spec in design_*.toml move_design.toml; do
  name=${spec%.toml}
  "$TAKT" design "$spec" --out "$out/$name" >/dev/null 2>"$out/$name.log" || fail "$name" "$out/$name.log"
  result=$out/$name/summary.json
  [ -f "$result" ] || result=$out/$name/batch.json  # a batch of moves
  echo "$name=$result"
  [ ! -f "$out/$name/pareto.csv" ] || echo "$name.front=$out/$name/pareto.csv"  # sorted by travel time
done
"$TAKT" cycle cell.toml --route foup,aligner,chamber,foup --out "$out/cycle" >/dev/null 2>"$out/cycle.log" ||
  fail cycle "$out/cycle.log"
echo "cycle=$out/cycle/cycle.json"
"$TAKT" transfer cell.toml --from foup --to chamber --out "$out/transfer" >/dev/null 2>"$out/transfer.log" ||
  fail transfer "$out/transfer.log"
echo "transfer=$out/transfer/summary.json"
# The cluster tool: a lot of 25 in each sequence (its steady cycle beside it) and the dual-blade swap at
# an etch chamber.
"$TAKT" lot cluster.toml --route foup,aligner,etch,cool,foup --wafers 25 --out "$out/lot" >/dev/null 2>"$out/lot.log" ||
  fail lot "$out/lot.log"
echo "lot=$out/lot/lot.json"
"$TAKT" lot cluster.toml --route foup,aligner,etch,cool,foup --wafers 25 --sequence swap --out "$out/swap_lot" \
  >/dev/null 2>"$out/swap_lot.log" || fail swap_lot "$out/swap_lot.log"
echo "swap_lot=$out/swap_lot/lot.json"
"$TAKT" swap cluster.toml --station pm1 --out "$out/swap" >/dev/null 2>"$out/swap.log" || fail swap "$out/swap.log"
echo "swap=$out/swap/summary.json"
# Its cycle in the swap sequence, and the robot-bound cluster's auto (the swap sequence unavailable there).
"$TAKT" cycle cluster.toml --route foup,aligner,etch,cool,foup --sequence swap --out "$out/swap_cycle" >/dev/null \
  2>"$out/swap_cycle.log" || fail swap_cycle "$out/swap_cycle.log"
echo "swap_cycle=$out/swap_cycle/cycle.json"
"$TAKT" cycle cluster_fast.toml --route foup,aligner,etch,cool,foup --sequence auto --out "$out/fast_auto" >/dev/null \
  2>"$out/fast_auto.log" || fail fast_auto "$out/fast_auto.log"
echo "fast_auto=$out/fast_auto/cycle.json"
# The knots: the paper's quintic-cubic profile in each format (the programs in counts), and a move.
knots() {
  local name=$1
  shift
  "$TAKT" export "$@" --out "$out/$name.txt" >/dev/null 2>"$out/$name.log" || fail "$name" "$out/$name.log"
  echo "$name=$out/$name.txt.json"
}
for format in pvt pvat; do knots "knots_$format" quintic_cubic_linear.toml --format "$format"; done
for format in galil pmac; do knots "knots_$format" quintic_cubic_linear.toml --format "$format" --counts-per-unit 1000; done
knots knots_move move.toml --format pvt
