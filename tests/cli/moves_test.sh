#!/usr/bin/env bash
# A move file with boundary states end to end (docs/move-spec.md, "Boundary states"): sampled, its
# first row is the file's start state and its last the target at rest, its finite differences keep
# the file's limits; evaluated and stopped from its moving start; a wrong boundary key refused.
set -uo pipefail
source "$(dirname "$0")/test_helpers.sh"
move="$DATA/moves/moving_start.toml"

"$TAKT" sample "$move" --rate 2000 --out "$work/rows.csv" >/dev/null || fail "sample"
python3 - "$work/rows.csv" <<'PY' || fail "rows"
import csv, sys
rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(open(sys.argv[1]))]
first, last = rows[0], rows[-1]
for key, want in (("r", 500), ("r_velocity", -150), ("theta_velocity", 0.4), ("theta_acceleration", 0.5)):
    assert abs(first[key] - want) <= 1e-9 * max(1, abs(want)), (key, first[key])
for key, want in (("r", 300), ("theta", 1.2), ("z", 6), ("r_velocity", 0), ("theta_velocity", 0)):
    assert abs(last[key] - want) <= 1e-9 * max(1, abs(want)), (key, last[key])
limits = {"r": (600, 1200), "theta": (1.5, 1.5), "z": (50, 300)}
for a, b, c in zip(rows, rows[1:], rows[2:]):
    dt = b["t"] - a["t"]
    if abs((c["t"] - b["t"]) - dt) > 1e-12:
        continue  # the last row, at the travel time
    for axis, (v, acc) in limits.items():
        assert abs(c[axis] - a[axis]) / (2 * dt) <= v * (1 + 1e-6), (axis, b["t"])
        assert abs(c[axis] - 2 * b[axis] + a[axis]) / dt ** 2 <= acc * 1.01 + 1e-6, (axis, b["t"])
PY

"$TAKT" evaluate "$move" >"$work/evaluate.json" || fail "evaluate"
python3 -c "import json,sys; d=json.load(open(sys.argv[1])); assert d['slip_ok'] and d['axes']['r']['distance'] == 200.0, d" \
  "$work/evaluate.json" || fail "evaluate figures"
"$TAKT" stop "$move" --at 0 --out "$work/stop" >/dev/null || fail "stop from the moving start"
python3 -c "import json,sys; d=json.load(open(sys.argv[1])); assert d['slip_ok'] and 0 < d['stop_time'] < 1.0 and d['aggressiveness'] > 0.5, d" \
  "$work/stop/summary.json" || fail "stop figures"

sed 's/^r_velocity/r_jerk/' "$move" >"$work/bad.toml"
expect_error "a wrong boundary key" "start.r_jerk" "$TAKT" evaluate "$work/bad.toml"

[ "$failures" -eq 0 ] || exit 1
echo "moves: all checks passed"
