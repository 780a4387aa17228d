#!/usr/bin/env bash
# Same seed, same bytes: `takt design` and `takt transfer` on 1 and 2 threads, and twice on the same count, writes
# byte-identical fronts and knees (knee.toml's comment names its source file, which differs here);
# summary.json differs only in the run's own threads and wall_time.
set -u
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
strip() { grep -v -e '"wall_time"' -e '"threads"' "$1"; }

# The jerk designs at fewer generations than the examples' own: the same searches, each smaller.
for example in design_cubic_linear design_quintic_cubic_paper design_cubic_rotational; do
  for threads in 1 2; do
    sed -e "s/^threads = .*/threads = $threads/" -e 's/^generations = .*/generations = 60/' \
      "$EXAMPLES/$example.toml" >"$work/$example-$threads.toml"
    grep -q "^threads = $threads" "$work/$example-$threads.toml" || fail "$example: no threads key to set"
  done
  "$TAKT" design "$work/$example-1.toml" --out "$work/$example/one" 2>/dev/null || fail "$example: 1 thread"
  "$TAKT" design "$work/$example-2.toml" --out "$work/$example/two" 2>/dev/null || fail "$example: 2 threads"
  "$TAKT" design "$work/$example-2.toml" --out "$work/$example/again" 2>/dev/null || fail "$example: rerun"
  for run in two again; do
    for f in "$work/$example/one"/*.csv; do
      cmp -s "$f" "$work/$example/$run/$(basename "$f")" || fail "$example: $(basename "$f") differs ($run)"
    done
    cmp -s <(grep -v '^#' "$work/$example/one/knee.toml") <(grep -v '^#' "$work/$example/$run/knee.toml") ||
      fail "$example: knee.toml differs ($run)"
    [ "$(strip "$work/$example/one/summary.json")" = "$(strip "$work/$example/$run/summary.json")" ] ||
      fail "$example: summary.json differs beyond threads and wall_time ($run)"
  done
  [ "$(wc -l <"$work/$example/one/pareto.csv")" -gt 10 ] || fail "$example: a front of fewer than 10 designs"
done
# A move design: the same best.toml and summary on 1 and 2 threads.
for threads in 1 2; do
  sed "s/^threads = .*/threads = $threads/" "$EXAMPLES/move_design.toml" >"$work/move-$threads.toml"
  "$TAKT" design "$work/move-$threads.toml" --out "$work/move/$threads" 2>/dev/null || fail "move design: $threads threads"
done
cmp -s <(grep -v '^#' "$work/move/1/best.toml") <(grep -v '^#' "$work/move/2/best.toml") || fail "move design: best.toml differs"
[ "$(strip "$work/move/1/summary.json")" = "$(strip "$work/move/2/summary.json")" ] ||
  fail "move design: summary.json differs beyond threads and wall_time"
# Shaped designs (the single-objective search and a robust NSGA-II run): the same bytes on 1 and 2
# threads; and shaper = "none" is the unshaped design itself.
for example in design_shaped design_shaped_robust; do
  for threads in 1 2; do
    sed -e "s/^threads = .*/threads = $threads/" -e 's/^generations = .*/generations = 15/' \
      -e 's/^population = .*/population = 24/' -e 's/^points = 9/points = 3/' -e 's/^damping_points = 4/damping_points = 2/' \
      -e "s|^robot = .*|robot = \"$EXAMPLES/robot_3s_window.toml\"|" "$EXAMPLES/$example.toml" >"$work/$example-$threads.toml"
    "$TAKT" design "$work/$example-$threads.toml" --out "$work/$example/$threads" 2>/dev/null || fail "$example: $threads threads"
  done
  for f in pareto.csv sensitivity.csv; do
    cmp -s "$work/$example/1/$f" "$work/$example/2/$f" || fail "$example: $f differs"
  done
  cmp -s <(grep -v '^#' "$work/$example/1/best.toml") <(grep -v '^#' "$work/$example/2/best.toml") ||
    fail "$example: best.toml differs"
done
sed 's/^generations = .*/generations = 20/' "$EXAMPLES/design_move_and_settle.toml" >"$work/plain.toml"
sed 's/^objective = "move-and-settle"/objective = "move-and-settle"\nshaper = "none"/' "$work/plain.toml" >"$work/none.toml"
grep -q '^shaper = "none"' "$work/none.toml" || fail "shaper none: no key set"
(cd "$EXAMPLES" && "$TAKT" design "$work/plain.toml" --out "$work/plain" 2>/dev/null && "$TAKT" design "$work/none.toml" --out "$work/none" 2>/dev/null) ||
  fail "shaper none: design"
for f in pareto.csv sensitivity.csv; do
  cmp -s "$work/plain/$f" "$work/none/$f" || fail "shaper none: $f differs from the unshaped design's"
done
# A transfer: the same path file, rows and summary on 1 and 2 threads.
for threads in 1 2; do
  "$TAKT" transfer "$EXAMPLES/cell.toml" --from foup --to chamber --population 12 --generations 20 \
    --threads "$threads" --out "$work/transfer/$threads" 2>/dev/null || fail "transfer: $threads threads"
done
for f in transfer.toml trajectory.csv; do
  cmp -s "$work/transfer/1/$f" "$work/transfer/2/$f" || fail "transfer: $f differs"
done
[ "$(strip "$work/transfer/1/summary.json")" = "$(strip "$work/transfer/2/summary.json")" ] ||
  fail "transfer: summary.json differs beyond threads and wall_time"

echo "determinism: $failures failed"
[ "$failures" -eq 0 ]
