#!/usr/bin/env bash
# takt solve end to end: a peer generator's cases (tests/data/time_optimal/) solved and checked from
# RESULTS.csv alone (the phases integrated here reach each target within the limits' jerk, no slower
# than the peer); the same bytes on one thread and two; bad rows reported in place; bad files refused.
set -uo pipefail
source "$(dirname "$0")/test_helpers.sh"
peer="$DATA/time_optimal/peer_durations.csv"
cut -d, -f1-11 "$peer" >"$work/cases.csv"

"$TAKT" solve "$work/cases.csv" --out "$work/one.csv" --threads 1 >/dev/null || fail "solve on one thread"
"$TAKT" solve "$work/cases.csv" --out "$work/two.csv" --threads 2 >/dev/null || fail "solve on two threads"
cmp -s "$work/one.csv" "$work/two.csv" || fail "results differ with the thread count"

python3 - "$work/one.csv" "$peer" <<'PY' || fail "results"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
peer = list(csv.DictReader(open(sys.argv[2])))
assert len(rows) == len(peer) > 100, len(rows)
assert list(rows[0].keys())[-5:] == ["duration", "brake_duration", "status", "message", "phases"]
for row, ref in zip(rows, peer):
    assert row["status"] == "ok" and row["message"] == "", row
    x = {k: float(row[k]) for k in ("p0", "v0", "a0", "pf", "vf", "af", "j_max")}
    p, v, a, total = x["p0"], x["v0"], x["a0"], 0.0
    for pair in row["phases"].split(";"):
        text_t, text_j = pair.split(":")
        t, j = float(text_t), float(text_j)
        assert repr(t) == text_t or float(repr(t)) == t, pair  # reads back to the same double
        assert t > 0 and abs(j) <= x["j_max"] * (1 + 1e-12), pair
        p, v, a = p + t * (v + t * (a / 2 + t * j / 6)), v + t * (a + t * j / 2), a + t * j
        total += t
    for got, want in ((p, x["pf"]), (v, x["vf"]), (a, x["af"])):
        assert abs(got - want) <= 1e-8 * max(1.0, abs(want)), (row, got, want)
    assert abs(total - float(row["duration"])) <= 1e-12 * total, row
    assert float(row["duration"]) <= float(ref["duration"]) * (1 + 1e-8), (row, ref["duration"])
PY

# With the optional min_duration column: the peer's time-synchronized durations, blocked intervals
# included, each reached from the phases alone; an empty field asks for no least duration.
synced="$DATA/time_optimal/peer_min_durations.csv"
cut -d, -f1-12 "$synced" >"$work/synced.csv"
echo "0,0,0,1,0,0,1,-1,1,-1,1," >>"$work/synced.csv"
echo "0,0,0,1,0,0,1,-1,1,-1,1,-3" >>"$work/synced.csv"
"$TAKT" solve "$work/synced.csv" --out "$work/synced_out.csv" >/dev/null || fail "solve with min_duration"
python3 - "$work/synced_out.csv" "$synced" <<'PY' || fail "min_duration results"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
peer = list(csv.DictReader(open(sys.argv[2])))
assert len(rows) == len(peer) + 2, len(rows)
for row, ref in zip(rows, peer):
    assert row["status"] == "ok", row
    x = {k: float(row[k]) for k in ("p0", "v0", "a0", "pf", "vf", "af")}
    p, v, a, total = x["p0"], x["v0"], x["a0"], 0.0
    for pair in row["phases"].split(";"):
        t, j = (float(f) for f in pair.split(":"))
        p, v, a = p + t * (v + t * (a / 2 + t * j / 6)), v + t * (a + t * j / 2), a + t * j
        total += t
    for got, want in ((p, x["pf"]), (v, x["vf"]), (a, x["af"])):
        assert abs(got - want) <= 1e-8 * max(1.0, abs(want)), (row, got, want)
    assert total >= float(row["min_duration"]) * (1 - 1e-12), row
    assert total <= float(ref["duration"]) * (1 + 1e-8), (row, ref["duration"])
assert rows[-2]["status"] == "ok" and abs(float(rows[-2]["duration"]) - 4 * 0.5 ** (1 / 3)) < 1e-12, rows[-2]
assert rows[-1]["status"] == "error" and "min_duration" in rows[-1]["message"], rows[-1]
PY

# Bad rows: their status and message, the other rows solved.
{
  echo "p0,v0,a0,pf,vf,af,v_max,v_min,a_max,a_min,j_max"
  echo "0,0,0,1,0,0,1,-1,1,-1,1"
  echo "nan,0,0,1,0,0,1,-1,1,-1,1"
  echo "0,0,0,1,0,0,1,0.5,1,-1,1"
  echo "0,0,0,1,0.9,-0.8,1,-1,1,-1,1"
  echo "0,0,0,1,0,0,fast,-1,1,-1,1"
  echo "0,0.5,0,-2,0,0,1,-1,1,-1,1"
} >"$work/bad_rows.csv"
"$TAKT" solve "$work/bad_rows.csv" --out "$work/bad_rows_out.csv" >/dev/null || fail "solve with bad rows"
python3 - "$work/bad_rows_out.csv" <<'PY' || fail "bad rows"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
status = [r["status"] for r in rows]
assert status == ["ok", "error", "error", "error", "error", "ok"], status
for r, field in zip(rows[1:5], ("start.position", "limits.v_min", "target.acceleration", "v_max")):
    assert field in r["message"] and r["duration"] == "" and r["phases"] == "", (field, r)
# Rest to rest over 1 unit at v = a = j = 1 reaches no limit: jerk +1, -1, +1 for t, 2t, t covers
# 2t^3, so t = (1/2)^(1/3) and the move takes 4t.
assert abs(float(rows[0]["duration"]) - 4 * 0.5 ** (1 / 3)) < 1e-12, rows[0]
PY

# Bad files: one line naming the file and the column, exit 2, no results written.
echo "p0,v0,a0,pf,vf,af,v_max,v_min,a_max,a_min,j_max,speed" >"$work/unknown.csv"
expect_error "unknown column" "unknown.csv:1: unknown column 'speed'" "$TAKT" solve "$work/unknown.csv" --out "$work/u.csv"
echo "p0,v0,a0,pf,vf,af,v_max,v_min,a_max,j_max" >"$work/missing.csv"
expect_error "missing column" "missing.csv:1: column 'a_min' is missing" "$TAKT" solve "$work/missing.csv" --out "$work/m.csv"
{ head -3 "$work/cases.csv"; head -4 "$work/cases.csv" | tail -1 | cut -c1-20; } >"$work/truncated.csv"
expect_error "truncated row" "truncated.csv:4: .* fields, the header has 11 columns" "$TAKT" solve "$work/truncated.csv" --out "$work/t.csv"
expect_error "no file" "nowhere.csv" "$TAKT" solve "$work/nowhere.csv" --out "$work/n.csv"
for f in u m t n; do [ -e "$work/$f.csv" ] && fail "a refused solve wrote $f.csv"; done

[ "$failures" -eq 0 ] || exit 1
echo "solve: all checks passed"
