#!/usr/bin/env bash
# takt stop end to end, checked from its files alone: on examples/move.toml the stop's first row is the
# motion's own row at the instant (takt sample), its last at rest, every row on the motion's curve
# (θ and z where the sampled plan has that r); on a loaded transfer of examples/cell.toml, --every
# gives stops that never go below the safety factor while the axes braked alone do; bad requests
# are refused.
set -uo pipefail
source "$(dirname "$0")/test_helpers.sh"

"$TAKT" stop "$EXAMPLES/move.toml" --at 0.3 --out "$work/at" >"$work/at.json" || fail "stop --at"
"$TAKT" sample "$EXAMPLES/move.toml" --rate 10000 --out "$work/plan.csv" || fail "sample"
python3 - "$work" <<'PY' || fail "stop --at rows"
import csv, json, math, sys
work = sys.argv[1]
s = json.load(open(f"{work}/at/summary.json"))
assert s == json.load(open(f"{work}/at.json"))
for key in ("stop_time", "path_length", "min_slip_margin", "peak_wafer_acceleration", "axis_brake_time",
            "axis_brake_min_slip_margin"):
    assert key in s, key
rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(open(f"{work}/at/trajectory.csv"))]
plan = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(open(f"{work}/plan.csv"))]
first = rows[0]
at = next(p for p in plan if abs(p["t"] - 0.3) < 1e-9)
for key in ("r", "theta", "z", "r_velocity", "theta_velocity", "r_acceleration", "theta_acceleration"):
    assert abs(first[key] - at[key]) <= 1e-9 * max(1, abs(at[key])), (key, first[key], at[key])
last = rows[-1]
assert all(last[k] == 0 for k in ("r_velocity", "theta_velocity", "z_velocity", "r_acceleration",
                                  "theta_acceleration", "z_acceleration")), last
assert abs(last["t"] - 0.3 - s["stop_time"]) < 1e-9
# On the curve: r falls along the plan, so θ and z follow from r by interpolating the plan's rows.
rs = [p["r"] for p in plan]
def plan_at_r(r, key):
    i = next(i for i in range(1, len(plan)) if rs[i] <= r)
    w = (rs[i - 1] - r) / (rs[i - 1] - rs[i]) if rs[i - 1] != rs[i] else 0.0
    return plan[i - 1][key] + w * (plan[i][key] - plan[i - 1][key])
for row in rows[::10]:
    assert abs(plan_at_r(row["r"], "theta") - row["theta"]) < 2e-4, row
    assert abs(plan_at_r(row["r"], "z") - row["z"]) < 2e-3, row
# The margin never below what the stop keeps (the plan itself breaks the safety factor here).
assert min(r["slip_margin"] for r in rows) >= s["required_slip_margin"] * (1 - 1e-9)
assert s["limits_ok"]
PY

# A loaded transfer: every stop keeps the safety factor; braked alone the axes throw the wafer.
"$TAKT" transfer "$EXAMPLES/cell.toml" --from aligner --to chamber --out "$work/leg" --population 12 \
  --generations 8 >/dev/null 2>&1 || fail "transfer"
"$TAKT" stop "$work/leg/transfer.toml" --cell "$EXAMPLES/cell.toml" --every 0.02 --out "$work/every" \
  >/dev/null || fail "stop --every"
python3 - "$work/every" <<'PY' || fail "stop --every"
import csv, json, sys
d = sys.argv[1]
s = json.load(open(f"{d}/summary.json"))
rows = list(csv.DictReader(open(f"{d}/stops.csv")))
assert list(rows[0].keys()) == ["at", "stop_time", "min_slip_margin", "axis_brake_time", "axis_brake_min_slip_margin"]
assert len(rows) == s["stops"] > 10
assert min(float(r["min_slip_margin"]) for r in rows) >= 1.2 * (1 - 1e-9), s
assert s["slip_ok"] and s["limits_ok"] and s["axis_brake_min_slip_margin"] < 1.2
assert s["longest_stop_time"] == max(float(r["stop_time"]) for r in rows)
PY
if command -v gnuplot >/dev/null; then [ -s "$work/every/stops.svg" ] || fail "stops.svg"; fi

expect_error "instant outside" "--at 5 lies outside" "$TAKT" stop "$EXAMPLES/move.toml" --at 5 --out "$work/x"
expect_error "path without a cell" "--cell is required" "$TAKT" stop "$work/leg/transfer.toml" --at 1 --out "$work/y"
expect_error "neither --at nor --every" "--at or --every" "$TAKT" stop "$EXAMPLES/move.toml" --out "$work/z"
for f in x y z; do [ -e "$work/$f" ] && fail "a refused stop wrote $f"; done

[ "$failures" -eq 0 ] || exit 1
echo "stop: all checks passed"
