#!/usr/bin/env bash
# Knot exports end to end: `takt export` in every format, `takt check` on pvt/pvat files (and its
# refusals: a changed knot, a cut file, a wrong checksum), the Galil counts adding up, a period grid,
# bad options refused with no file written, `takt --version` and duration_multiple in evaluate.
set -u
# shellcheck source=test_helpers.sh
source "$(dirname "$0")/test_helpers.sh"
number() { grep -o "\"$1\": [-0-9.e+]*" "$2" | head -n 1 | sed 's/.*: //'; }

"$TAKT" --version | grep -qx 'takt [0-9]*\.[0-9]*\.[0-9]*' || fail "--version: '$("$TAKT" --version)'"

spec="$EXAMPLES/quintic_cubic_linear.toml"
for format in pvt pvat; do
  "$TAKT" export "$spec" --format $format --out "$work/$format.csv" 2>/dev/null || fail "export $format"
  grep -q '"format": "takt-knots-1"' "$work/$format.csv.json" || fail "$format sidecar format"
  grep -q "\"takt_version\": \"$("$TAKT" --version | cut -d' ' -f2)\"" "$work/$format.csv.json" ||
    fail "$format sidecar version"
  grep -q "$(sha256sum "$work/$format.csv" | cut -c1-64)" "$work/$format.csv.json" || fail "$format sha256"
  "$TAKT" check "$work/$format.csv" >"$work/check.json" || fail "check $format"
  grep -q '"ok": true' "$work/check.json" || fail "check $format output"
  error=$(number max_position_error "$work/$format.csv.json")
  awk -v e="$error" 'BEGIN { exit !(e > 0 && e <= 0.001) }' || fail "$format max_position_error $error"
done
head -n 1 "$work/pvt.csv" | grep -qx 't,position,velocity' || fail "pvt header"
head -n 1 "$work/pvat.csv" | grep -qx 't,position,velocity,acceleration' || fail "pvat header"
# Fewer knots at a looser tolerance or with quintics; never more than at 1 um with cubics.
[ "$(number knots "$work/pvat.csv.json")" -lt "$(number knots "$work/pvt.csv.json")" ] || fail "pvat knots"

# A changed knot, a cut file, a wrong checksum: exit 2.
cp "$work/pvt.csv" "$work/edit.csv"
sed 's/"file": "pvt.csv"/"file": "edit.csv"/' "$work/pvt.csv.json" >"$work/edit.csv.json"
sed -i '5s/,\([0-9]\)/,9/' "$work/edit.csv"
expect_error "changed knot" "edit.csv: the SHA-256 differs" "$TAKT" check "$work/edit.csv"
head -n 10 "$work/pvt.csv" >"$work/cut.csv"
expect_error "cut file" "cut.csv: line 10: position is not at rest" "$TAKT" check "$work/cut.csv"
cp "$work/pvt.csv" "$work/sum.csv"
sed 's/"sha256": "\(.\)/"sha256": "0\1/; s/"sha256": "00/"sha256": "1/' "$work/pvt.csv.json" >"$work/sum.csv.json"
expect_error "wrong checksum" "sum.csv: the SHA-256 differs" "$TAKT" check "$work/sum.csv"
expect_error "limit between knots" "over --acceleration 1900" "$TAKT" check "$work/pvt.csv" --acceleration 1900

# A period grid: every interval whole milliseconds, the travel time rounded up.
"$TAKT" export "$spec" --format pvt --period 0.001 --out "$work/grid.csv" 2>/dev/null || fail "export --period"
awk -F, 'NR > 2 { d = ($1 - t) * 1000; if (d < 0.999999 || (d - int(d + 0.5)) ^ 2 > 1e-12) bad = 1 }
         NR > 1 { t = $1 } END { exit bad }' "$work/grid.csv" || fail "intervals not whole periods"
"$TAKT" check "$work/grid.csv" >/dev/null || fail "check of the grid"

# Galil: incremental counts add up to the distance in counts, even sample times from 2 to 2048.
"$TAKT" export "$spec" --format galil --counts-per-unit 1000 --out "$work/a.dmc" 2>/dev/null || fail "galil"
awk -F'[=,]' '/^PVA=/ { if ($4 == 0) { closed = 1; next } sum += $2; if ($4 % 2 || $4 < 2 || $4 > 2048) bad = 1 }
              END { exit !(sum == 680000 && closed && !bad) }' "$work/a.dmc" || fail "galil counts"
grep -qx 'BTA' "$work/a.dmc" || fail "galil BT"
# A time-optimal move on the sample grid: every axis' segments on the ticks, each axis' counts add up.
"$TAKT" export "$EXAMPLES/move.toml" --format galil --counts-per-unit r=1000,theta=100000,z=1000 \
  --axes r=A,theta=B,z=C --period 0.00390625 --out "$work/m.dmc" 2>/dev/null || fail "galil move"
awk -F'[=,]' '/^PVA=/ { r += $2 } /^PVB=/ { t += $2 } /^PVC=/ { z += $2 }
              END { exit !(r == -310000 && t == 157080 && z == 8000) }' "$work/m.dmc" || fail "galil move counts"
grep -q '"max_position_error": [0-9.]*e-1[0-9]' "$work/m.dmc.json" || fail "galil move not exact on the ticks"
# PMAC: the last X position is the distance in counts.
"$TAKT" export "$spec" --format pmac --counts-per-unit 1000 --out "$work/a.pmc" 2>/dev/null || fail "pmac"
tail -n 2 "$work/a.pmc" | head -n 1 | grep -q '^X680000.0000:0.0000$' || fail "pmac end '$(tail -n 2 "$work/a.pmc")'"
# A move as PVT: one pair of columns per moving axis.
"$TAKT" export "$EXAMPLES/move.toml" --format pvt --out "$work/move.csv" 2>/dev/null || fail "move pvt"
head -n 1 "$work/move.csv" | grep -qx 't,r,r_velocity,theta,theta_velocity,z,z_velocity' || fail "move header"
"$TAKT" check "$work/move.csv" >/dev/null || fail "check of the move"

# Bad options: one line naming the option, exit 2, no file.
for bad in "--tolerance 0" "--tolerance -1" "--tolerance nan" "--period 0" "--period -0.001"; do
  # shellcheck disable=SC2086
  expect_error "$bad" "${bad%% *}" "$TAKT" export "$spec" --format pvt --out "$work/bad.csv" $bad
  [ -e "$work/bad.csv" ] && fail "$bad wrote a file"
done
expect_error "galil without counts" "--counts-per-unit" "$TAKT" export "$spec" --format galil --out "$work/bad.dmc"
expect_error "galil period" "--period" "$TAKT" export "$spec" --format galil --counts-per-unit 1 --period 0.001 --out "$work/bad.dmc"
expect_error "too many galil segments" "--tolerance.*255" \
  "$TAKT" export "$DATA/slow_long_move.toml" --format galil --counts-per-unit 1000 --tolerance 1e-7 --out "$work/bad.dmc"
expect_error "pvat of a trapezoid" "--format" "$TAKT" export "$EXAMPLES/trapezoid_linear.toml" --format pvat --out "$work/bad.csv"
expect_error "one letter for every axis" "--axes" "$TAKT" export "$EXAMPLES/move.toml" --format galil --counts-per-unit 1000 --axes A --out "$work/bad.dmc"
expect_error "not a galil axis" "--axes" "$TAKT" export "$spec" --format galil --counts-per-unit 1000 --axes X --out "$work/bad.dmc"
expect_error "unknown format" "--format" "$TAKT" export "$spec" --format csv --out "$work/bad.csv"
ls "$work" | grep -q 'bad\.' && fail "a refused export wrote a file"

# duration_multiple: evaluate reports the rounded travel time.
sed 's/^kind = "bezier"/kind = "bezier"\nduration_multiple = 0.004/' "$spec" >"$work/tick.toml"
"$TAKT" evaluate "$work/tick.toml" >"$work/tick.json" || fail "evaluate duration_multiple"
awk -v t="$(number travel_time "$work/tick.json")" 'BEGIN { n = t / 0.004; exit !((n - int(n + 0.5)) ^ 2 < 1e-12 && t >= 1.5301 && t < 1.5342) }' ||
  fail "travel_time $(number travel_time "$work/tick.json") is not a multiple of 4 ms"

[ "$failures" -eq 0 ] && echo "knots: all checks passed"
exit $((failures > 0))
