#!/usr/bin/env bash
# Exports a controller can trust: `takt sample --sidecar` + `takt check` catch changed, cut-short and
# out-of-limit files; a `takt sample` killed (SIGKILL) in the middle of a large export leaves the target
# path holding nothing or the complete previous file, never a part.
set -u
# shellcheck source=test_helpers.sh
source "$(dirname "$0")/test_helpers.sh"

spec="$EXAMPLES/quintic_cubic_linear.toml"
"$TAKT" sample "$spec" --rate 10000 --out "$work/move.csv" --sidecar || fail "sample --sidecar"
[ -f "$work/move.csv.json" ] || fail "no sidecar"
[ "$(stat -c %a "$work/move.csv")" = "$(umask -S >/dev/null; printf '%o' $((0666 & ~$(umask))))" ] ||
  fail "the export's permissions $(stat -c %a "$work/move.csv") ignore the umask"
"$TAKT" check "$work/move.csv" >"$work/check.json" || fail "check of a fresh export"
grep -q '"ok": true' "$work/check.json" && grep -q '"samples": 15303' "$work/check.json" || fail "check output"
grep -q "$(sha256sum "$work/move.csv" | cut -c1-64)" "$work/move.csv.json" || fail "sidecar sha256 is not the file's"
# Every data row plus the header, as the sidecar states.
[ "$(($(wc -l <"$work/move.csv") - 1))" -eq 15303 ] || fail "row count"

# One digit changed: the hash says so.
cp "$work/move.csv" "$work/edit.csv"
sed 's/"file": "move.csv"/"file": "edit.csv"/' "$work/move.csv.json" >"$work/edit.csv.json"
sed -i '5000s/^\([0-9.]*\),\([0-9]\)/\1,9/' "$work/edit.csv"
expect_error "changed file" "edit.csv: sha256 differs" "$TAKT" check "$work/edit.csv"
# Cut short at a line end: without the sidecar the end is not at rest, with it the hash differs.
head -n 9000 "$work/move.csv" >"$work/cut.csv"
expect_error "cut file" "cut.csv:9000: the move must end at rest" "$TAKT" check "$work/cut.csv"
head -c 300000 "$work/move.csv" >"$work/part.csv"
expect_error "cut mid-line" "part.csv:.*no newline" "$TAKT" check "$work/part.csv"
# NaN, time going back, a sidecar for another file, limits.
sed '100s/^\([^,]*\),[^,]*/\1,nan/' "$work/move.csv" >"$work/nan.csv"
expect_error "NaN" "nan.csv:100: column position is not a finite number" "$TAKT" check "$work/nan.csv"
sed '101s/^[^,]*/0.001/' "$work/move.csv" >"$work/back.csv"
expect_error "time back" "back.csv:101: time must increase" "$TAKT" check "$work/back.csv"
cp "$work/move.csv.json" "$work/other.json"
expect_error "other sidecar" "the sidecar describes \"move.csv\"" "$TAKT" check "$work/cut.csv" --sidecar "$work/other.json"
expect_error "velocity limit" "move.csv:[0-9]*: velocity .* exceeds the limit 700" "$TAKT" check "$work/move.csv" --velocity 700
expect_error "bad limit" "--jerk must be a finite number > 0" "$TAKT" check "$work/move.csv" --jerk -1
"$TAKT" check "$work/move.csv" --velocity 749 --acceleration 1927 --deceleration 1575 --jerk 49775 >/dev/null ||
  fail "check within the profile's own peaks"
printf '{"format": "takt-trajectory-1", "file": "move.csv"}\n' >"$work/bad.json"
expect_error "sidecar missing keys" "bad.json: kind is missing" "$TAKT" check "$work/move.csv" --sidecar "$work/bad.json"

# A profile with boundary states: its rows start and end at the spec's states, and check follows
# the sidecar's; read here alone, the rows keep the limits and their positions integrate the
# velocities.
moving="$DATA/profiles/moving_ends.toml"
"$TAKT" sample "$moving" --rate 10000 --out "$work/moving.csv" --sidecar || fail "sample with boundary states"
"$TAKT" check "$work/moving.csv" >"$work/moving.json" || fail "check with boundary states"
grep -q "at the sidecar's boundary states at both ends" "$work/moving.json" || fail "boundary states not checked"
python3 - "$work/moving.csv" <<'PY' || fail "rows with boundary states"
import csv, sys
rows = [[float(x) for x in r] for r in list(csv.reader(open(sys.argv[1])))[1:]]
assert rows[0][1:4] == [0.0, 300.0, 500.0], rows[0]
assert rows[-1][1:5] == [-50.0, -100.0, 200.0, 0.0], rows[-1]
x = 0.0
for before, row in zip(rows, rows[1:]):
    dt = row[0] - before[0]
    x += dt * (before[2] + row[2]) / 2
    assert abs(row[1] - x) < 1e-4, (row, x)
    # Running backwards: the deceleration limit bounds the positive acceleration.
    assert abs(row[2]) <= 800 * (1 + 1e-9) and -4000 * (1 + 1e-9) <= row[3] <= 3000 * (1 + 1e-9), row
PY
sed 's/"velocity": 300.0/"velocity": 301.0/' "$work/moving.csv.json" >"$work/other_start.json"
expect_error "another start state" "moving.csv:2: the first row is not the sidecar's start state" \
  "$TAKT" check "$work/moving.csv" --sidecar "$work/other_start.json"
expect_error "boundary states without their sidecar" "moving.csv:2: the move must start at rest" \
  "$TAKT" check "$work/moving.csv" --no-sidecar
expect_error "simulate with boundary states" "start: takt simulate takes profiles from rest to rest" \
  "$TAKT" simulate "$moving"

# SIGKILL during a large export (~90 MB at 500 kHz): the target holds the previous file or the
# complete new one. The first round has no previous file: nothing or the complete file. Each round kills
# once the export's temporary file exists and holds at least a given size (polled, not timed), so the
# kill lands mid-export however fast or slow the machine; a round whose export ends first still checks
# the target but does not count as a kill.
big="$EXAMPLES/cubic_linear.toml"
"$TAKT" sample "$big" --rate 500000 --out "$work/full.csv" || fail "large export"
target="$work/export/move.csv"
mkdir -p "$work/export"
poll_limit_s=120   # waiting longer than this for the temporary file means the export never started
interrupted=0
size_of_temporary() { stat -c %s "$work/export"/.move.csv.tmp-* 2>/dev/null | head -n 1; }
for threshold in 0 1000000 10000000 30000000 60000000; do  # bytes written before the kill
  [ -e "$target" ] && cp "$target" "$work/previous.csv"
  "$TAKT" sample "$big" --rate 500000 --out "$target" &
  pid=$!
  deadline=$((SECONDS + poll_limit_s))
  while kill -0 "$pid" 2>/dev/null && [ "$SECONDS" -lt "$deadline" ]; do
    size=$(size_of_temporary)
    [ -n "$size" ] && [ "$size" -ge "$threshold" ] && break
    sleep 0.001
  done
  [ "$SECONDS" -ge "$deadline" ] && fail "no temporary file of $threshold bytes within ${poll_limit_s}s"
  kill -KILL "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
  if ls "$work/export"/.move.csv.tmp-* >/dev/null 2>&1; then
    interrupted=$((interrupted + 1))  # killed while writing: its temporary file stays behind
    rm -f "$work/export"/.move.csv.tmp-*
  fi
  if [ -e "$target" ]; then
    if [ -e "$work/previous.csv" ]; then
      cmp -s "$target" "$work/previous.csv" || cmp -s "$target" "$work/full.csv" ||
        fail "after SIGKILL at $threshold bytes the target is neither the previous nor the complete file"
    else
      cmp -s "$target" "$work/full.csv" || fail "after SIGKILL at $threshold bytes the target is a partial file"
    fi
  fi
  # The round's end state for the next: a complete previous file, from a small export.
  [ -e "$target" ] || "$TAKT" sample "$EXAMPLES/cubic_linear.toml" --rate 100 --out "$target"
done
[ "$interrupted" -ge 1 ] || fail "no SIGKILL landed during an export (the test did not test)"

echo "export: $failures failed ($interrupted kills landed mid-export)"
[ "$failures" -eq 0 ]
