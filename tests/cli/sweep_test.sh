#!/usr/bin/env bash
# takt sweep end to end (docs/sweep-spec.md), checked from its files: results.csv's figures for three
# cases equal `takt evaluate` run on the case's own file, each case file is the base but for its
# values, a refused value is a failed case and the sweep goes on; a sweep killed (SIGKILL) after some
# cases and run again gives the same results.csv without running a finished case again; a cell
# command's case equals its direct run; a timeout fails its cases; bad sweep files are refused.
set -uo pipefail
source "$(dirname "$0")/test_helpers.sh"

cp "$EXAMPLES/move.toml" "$EXAMPLES/cell.toml" "$work/"
cat >"$work/move_sweep.toml" <<'EOF'
kind = "sweep"
base = "move.toml"
command = "evaluate"
[[vary]]
key = "axis.r.limits.velocity"
range = [400.0, 1200.0]
count = 10
[[vary]]
key = "wafer.friction_coefficient"
values = [0.1, 0.2, 0.35, -0.5]
EOF

"$TAKT" sweep "$work/move_sweep.toml" --out "$work/a" --workers 2 2>"$work/a.err" || fail "sweep: $(tail -1 "$work/a.err")"
for case in 0000 0013 0038; do
  "$TAKT" evaluate "$work/a/cases/$case/case.toml" >"$work/direct_$case.json" || fail "evaluate case $case"
done
python3 - "$work" <<'PY' || fail "results.csv against direct runs"
import csv, json, sys, tomllib
work = sys.argv[1]
rows = list(csv.DictReader(open(f"{work}/a/results.csv")))
assert len(rows) == 40, len(rows)
assert list(rows[0])[:5] == ["case", "axis.r.limits.velocity", "wafer.friction_coefficient", "status", "message"]

def flat(value, name=""):
    if isinstance(value, dict):
        for k, v in value.items():
            yield from flat(v, f"{name}.{k}" if name else k)
    elif isinstance(value, list):
        for i, v in enumerate(value):
            yield from flat(v, f"{name}.{i}")
    else:
        yield name, value

for case in ("0000", "0013", "0038"):
    row = next(r for r in rows if r["case"] == case)
    direct = dict(flat(json.load(open(f"{work}/direct_{case}.json"))))
    assert row["status"] == "ok", row
    for key, value in direct.items():
        cell = row[key]
        if value is None:
            assert cell == "", (case, key, cell)
        elif isinstance(value, bool):
            assert cell == str(value).lower(), (case, key, cell)
        elif isinstance(value, (int, float)):
            assert float(cell) == float(value), (case, key, cell, value)
        else:
            assert cell == value, (case, key, cell)
# The grid: velocity slowest, 400 + k·800/9 with both ends; friction fastest.
base = tomllib.load(open(f"{work}/move.toml", "rb"))
frictions = [0.1, 0.2, 0.35, -0.5]
for n, row in enumerate(rows):
    velocity = 400.0 + (n // 4) * 800.0 / 9.0
    assert abs(float(row["axis.r.limits.velocity"]) - velocity) <= 1e-9 * velocity, (n, row)
    assert float(row["wafer.friction_coefficient"]) == frictions[n % 4]
    case = tomllib.load(open(f"{work}/a/cases/{row['case']}/case.toml", "rb"))
    assert case["axis"]["r"]["limits"]["velocity"] == float(row["axis.r.limits.velocity"])
    assert case["wafer"]["friction_coefficient"] == frictions[n % 4]
    case["axis"]["r"]["limits"]["velocity"] = base["axis"]["r"]["limits"]["velocity"]
    case["wafer"]["friction_coefficient"] = base["wafer"]["friction_coefficient"]
    assert case == base, row["case"]
    if frictions[n % 4] < 0:
        assert row["status"] == "failed" and "friction_coefficient" in row["message"], row
        assert row["travel_time"] == "", row
    else:
        assert row["status"] == "ok" and row["message"] == "", row
summary = json.load(open(f"{work}/a/sweep.json"))
assert (summary["cases"], summary["ok"], summary["failed"]) == (40, 30, 10), summary
PY
[ -s "$work/a/report/index.html" ] || fail "no report"

# Killed after some cases, then run again: the same table, and no finished case run again.
poll_limit_s=60
"$TAKT" sweep "$work/move_sweep.toml" --out "$work/k" --workers 1 2>/dev/null &
pid=$!
deadline=$((SECONDS + poll_limit_s))
until [ "$(ls "$work"/k/cases/*/done.json 2>/dev/null | wc -l)" -ge 5 ] || [ "$SECONDS" -ge "$deadline" ]; do
  sleep 0.001
done
kill -KILL "$pid" 2>/dev/null
wait "$pid" 2>/dev/null
finished=$(ls "$work"/k/cases/*/done.json 2>/dev/null | wc -l)
[ "$finished" -ge 5 ] || fail "no case finished within ${poll_limit_s}s"
[ "$finished" -lt 40 ] || fail "the kill landed after the last case (the test did not test)"
[ -e "$work/k/results.csv" ] && fail "a killed sweep wrote results.csv"
stat -c '%n %i %Y %y' "$work"/k/cases/*/done.json >"$work/before"
"$TAKT" sweep "$work/move_sweep.toml" --out "$work/k" 2>"$work/k.err" || fail "resumed sweep"
cmp -s "$work/a/results.csv" "$work/k/results.csv" || fail "a resumed sweep's results.csv differs"
grep -q "($finished done before)\|, $finished done before)" "$work/k.err" || fail "resumed: not $finished done before: $(head -1 "$work/k.err")"
while read -r name rest; do
  [ "$(stat -c '%n %i %Y %y' "$name")" = "$name $rest" ] || fail "finished case run again: $name"
done <"$work/before"
[ "$(ls "$work"/k/cases/*/done.json | wc -l)" -eq 40 ] || fail "resumed: not every case done"

# A cell command: the case's summary is its direct run's, but for the run's own keys.
cat >"$work/cell_sweep.toml" <<'EOF'
kind = "sweep"
base = "cell.toml"
command = "transfer"
args = { from = "foup", to = "aligner", population = 8, generations = 2 }
[[vary]]
key = "station.aligner.theta"
values = [1.2, 1.5]
EOF
"$TAKT" sweep "$work/cell_sweep.toml" --out "$work/c" 2>"$work/c.err" || fail "cell sweep: $(tail -1 "$work/c.err")"
"$TAKT" transfer "$work/c/cases/0001/case.toml" --from foup --to aligner --population 8 --generations 2 \
  --threads 1 --out "$work/c_direct" 2>/dev/null || fail "direct transfer"
python3 - "$work" <<'PY' || fail "cell sweep against its direct run"
import csv, json, sys
work = sys.argv[1]
row = list(csv.DictReader(open(f"{work}/c/results.csv")))[1]
direct = json.load(open(f"{work}/c_direct/summary.json"))
assert row["case"] == "0001" and row["status"] == "ok", row
assert float(row["transfer_time"]) == direct["transfer_time"], (row["transfer_time"], direct["transfer_time"])
assert "wall_time" not in row and "threads" not in row and "takt_version" not in row
PY

# A timeout: every case stopped and recorded as failed.
sed 's/^command = "evaluate"/command = "evaluate"\ntimeout = 0.0001/' "$work/move_sweep.toml" >"$work/timeout.toml"
"$TAKT" sweep "$work/timeout.toml" --out "$work/t" 2>/dev/null || fail "timeout sweep"
python3 - "$work" <<'PY' || fail "timed-out cases"
import csv, sys
rows = list(csv.DictReader(open(f"{sys.argv[1]}/t/results.csv")))
assert all(r["status"] == "failed" and "timeout" in r["message"] for r in rows), rows[0]
PY

# Bad sweep files: one line naming the key, exit 2, nothing written.
bad() {  # bad NAME PATTERN TEXT
  printf '%s\n' "$3" >"$work/bad_$1.toml"
  expect_error "$1" "$2" "$TAKT" sweep "$work/bad_$1.toml" --out "$work/bad_$1"
  [ -e "$work/bad_$1" ] && fail "$1: wrote $work/bad_$1"
}
head='kind = "sweep"
base = "move.toml"
command = "evaluate"'
bad unknown_key "unknown key 'vary\[0\].step'" "$head
[[vary]]
key = \"wafer.friction_coefficient\"
values = [0.2]
step = 1"
bad base_key "vary\[0\].key: wafer.friction: not a key" "$head
[[vary]]
key = \"wafer.friction\"
values = [0.2]"
bad empty_range "vary\[0\].range is empty" "$head
[[vary]]
key = \"wafer.friction_coefficient\"
range = [0.3, 0.1]
count = 3"
bad count_0 "vary\[0\].count must be" "$head
[[vary]]
key = \"wafer.friction_coefficient\"
range = [0.1, 0.3]
count = 0"
bad no_base "base: .*absent.toml does not exist" 'kind = "sweep"
base = "absent.toml"
command = "evaluate"
[[vary]]
key = "wafer.friction_coefficient"
values = [0.2]'

echo "sweep: $failures failed (a kill after $finished of 40 cases)"
[ "$failures" -eq 0 ]
