#!/usr/bin/env bash
# End-to-end runs of the takt command on the paper's examples (bad files: bad_inputs_test.sh)
# Needs TAKT, EXAMPLES and DATA in the environment.
set -u
failures=0
checks=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
check() { checks=$((checks + 1)); }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# Every example evaluates to a JSON object with every key.
for spec in "$EXAMPLES"/*.toml; do
  grep -qE '^kind = "(bezier|scurve|time-optimal|trapezoid)"' "$spec" || continue
  grep -q '^kind = "move"' "$spec" && continue  # a coordinated move: checked below
  check
  if ! out=$("$TAKT" evaluate "$spec" 2>"$work/err"); then
    fail "evaluate $spec: $(cat "$work/err")"
    continue
  fi
  for key in kind travel_time distance peak_velocity peak_acceleration peak_deceleration peak_jerk \
             accel_time cruise_time decel_time; do
    grep -q "\"$key\":" <<<"$out" || fail "evaluate $spec: no key $key"
  done
done

# Table 9: the exact travel time of the quintic–cubic profile is 1.53011 s.
check
t=$("$TAKT" evaluate "$EXAMPLES/quintic_cubic_linear.toml" | sed -n 's/.*"travel_time": *\([0-9.]*\).*/\1/p')
awk -v t="$t" 'BEGIN { exit !(t > 1.530105 && t < 1.530115) }' || fail "quintic_cubic travel_time $t"

# Sampling: header, rows at k/rate, a last row at exactly the travel time with position = distance.
check
csv="$work/trajectory.csv"
if "$TAKT" sample "$EXAMPLES/quintic_cubic_linear.toml" --rate 1000 --out "$csv" 2>"$work/err"; then
  [ "$(head -n 1 "$csv")" = "t,position,velocity,acceleration,jerk" ] || fail "sample header: $(head -n 1 "$csv")"
  [ "$(sed -n 3p "$csv" | cut -d, -f1)" = "0.001" ] || fail "sample second time stamp: $(sed -n 3p "$csv")"
  rows=$(($(wc -l <"$csv") - 1))
  [ "$rows" -eq 1532 ] || fail "sample rows: $rows (expected 1531 at k/1000 plus the end)"
  last=$(tail -n 1 "$csv")
  [ "$(cut -d, -f2- <<<"$last")" = "680,0,0,0" ] || fail "sample last row: $last"
  awk -F, -v t="$t" '{ exit !($1 == t) }' <<<"$last" || fail "sample last time ${last%%,*} != $t"
else
  fail "sample: $(cat "$work/err")"
fi

# A second export over an existing file replaces it whole.
check
"$TAKT" sample "$EXAMPLES/cubic_linear.toml" --rate 100 --out "$csv" 2>/dev/null || fail "sample over an existing file"
[ "$(tail -n 1 "$csv" | cut -d, -f2)" = "680" ] || fail "second export incomplete"
ls -a "$work" | grep -q 'tmp-' && fail "a temporary file was left behind"

# Response surfaces: the paper's Table 1 pools z3^2 then z2*z3 (Eq 10).
check
if fit=$("$TAKT" rsm fit "$EXAMPLES/paper_table1.csv" 2>"$work/err"); then
  tr -d ' \n' <<<"$fit" | grep -q '"dropped":\["z3^2","z2\*z3"\]' || fail "rsm fit: pooled terms: $(tr -d ' \n' <<<"$fit" | grep -o '"dropped":[^]]*]')"
  for key in '"full"' '"pooled"' '"terms"' '"coefficients"' '"r2"' '"adj_r2"' '"pred_r2"' '"anova"' '"adj_ss"' '"adj_ms"'; do
    grep -q "$key" <<<"$fit" || fail "rsm fit: no key $key"
  done
else
  fail "rsm fit: $(cat "$work/err")"
fi
check
if "$TAKT" rsm quintic-jerk --out "$work/rsm" 2>"$work/err"; then
  for f in table.csv fit_grid.json fit_exact.json; do [ -s "$work/rsm/$f" ] || fail "rsm quintic-jerk: no $f"; done
  [ "$(wc -l <"$work/rsm/table.csv")" -eq 21 ] || fail "rsm quintic-jerk: table rows"
  head -n 1 "$work/rsm/table.csv" | grep -q '^run,z1,z2,z3,x3,x4,x5,grid_peak_jerk,exact_peak_jerk$' || fail "rsm table header"
else
  fail "rsm quintic-jerk: $(cat "$work/err")"
fi
# Design: the three outputs and a knee spec that evaluate accepts (determinism: determinism_test.sh).
check
spec="$work/design.toml"
sed 's/^generations = 250/generations = 40/' "$EXAMPLES/design_cubic_linear.toml" >"$spec"
if "$TAKT" design "$spec" --out "$work/d2" 2>"$work/err"; then
  for f in pareto.csv knee.toml summary.json; do [ -s "$work/d2/$f" ] || fail "design: no $f"; done
  head -n 1 "$work/d2/pareto.csv" | grep -q '^travel_time,peak_jerk,velocity,accel_time,accel_r1$' || fail "design: pareto header"
  "$TAKT" evaluate "$work/d2/knee.toml" >/dev/null || fail "design: knee.toml does not evaluate"
  for key in knee hypervolume reference_point evaluations seed wall_time; do
    grep -q "\"$key\"" "$work/d2/summary.json" || fail "design: summary has no $key"
  done
else
  fail "design: $(cat "$work/err")"
fi
check
sed 's/^generations = 250/generations = 20/' "$EXAMPLES/design_quintic_cubic_paper.toml" >"$work/paper.toml"
if "$TAKT" design "$work/paper.toml" --out "$work/dp" 2>"$work/err"; then
  for f in pareto.csv decel_pareto.csv knee.toml summary.json; do [ -s "$work/dp/$f" ] || fail "design paper: no $f"; done
  grep -q '^\[decel\]' "$work/dp/knee.toml" || fail "design paper: knee.toml has no decel ramp"
  "$TAKT" evaluate "$work/dp/knee.toml" >/dev/null || fail "design paper: knee.toml does not evaluate"
else
  fail "design paper: $(cat "$work/err")"
fi
check
sed 's/^generations = 250/generations = 10/' "$EXAMPLES/design_batch.toml" >"$work/batch.toml"
if "$TAKT" design "$work/batch.toml" --out "$work/batch" 2>"$work/err"; then
  for move in extend-680 extend-400 rotate-90 extend-680-quintic; do
    for f in pareto.csv knee.toml summary.json; do [ -s "$work/batch/$move/$f" ] || fail "batch: no $move/$f"; done
  done
  [ -s "$work/batch/batch.json" ] || fail "batch: no batch.json"
else
  fail "batch: $(cat "$work/err")"
fi
# Simulation on the built-in robot and on the example robot file.
check
if sim=$("$TAKT" simulate "$EXAMPLES/cubic_linear.toml" --out "$work/sim" 2>"$work/err"); then
  for key in travel_time settling_time move_and_settle residual_peak max_tracking_error wafer_slip \
             peak_wafer_acceleration repeats; do
    grep -q "\"$key\":" <<<"$sim" || fail "simulate: no key $key"
  done
  head -n 1 "$work/sim/timeseries.csv" | grep -q '^t,command,encoder,tracking_error,tip,wafer_slip$' || fail "simulate: timeseries header"
  "$TAKT" simulate "$EXAMPLES/cubic_linear.toml" --robot "$EXAMPLES/robot.toml" | grep -v '"repeat' >"$work/sim2" || fail "simulate --robot"
  grep -v '"repeat' <<<"$sim" | cmp -s - "$work/sim2" || fail "simulate: examples/robot.toml differs from the built-in robot"
else
  fail "simulate: $(cat "$work/err")"
fi
# Spectrum and modal identification.
check
if out=$("$TAKT" spectrum "$EXAMPLES/cubic_linear.toml" --band 11.5:12.5 --out "$work/spec" 2>"$work/err"); then
  grep -q '"band_energy":' <<<"$out" || fail "spectrum: no band_energy"
  head -n 1 "$work/spec/spectrum.csv" | grep -q '^frequency,energy$' || fail "spectrum: csv header"
else
  fail "spectrum: $(cat "$work/err")"
fi
check
"$TAKT" spectrum "$EXAMPLES/cubic_linear.toml" --band 12:11 >/dev/null 2>"$work/err"
[ $? -eq 2 ] && grep -q '^error: the band' "$work/err" || fail "spectrum: reversed band accepted"
check
awk 'BEGIN { print "t,z"; pi = atan2(0, -1); w = 2 * pi * 12.1; for (i = 0; i < 6000; i++) { t = i / 2000;
  printf "%.6f,%.9f\n", t, exp(-0.02 * w * t) * sin(w * sqrt(1 - 0.0004) * t) } }' >"$work/impact.csv"
if out=$("$TAKT" modal "$work/impact.csv" 2>"$work/err"); then
  f=$(sed -n 's/.*"frequency": *\([0-9.]*\).*/\1/p' <<<"$out")
  awk -v f="$f" 'BEGIN { exit !(f > 12.08 && f < 12.12) }' || fail "modal: frequency $f"
else
  fail "modal: $(cat "$work/err")"
fi
check

# ILC: the learned input and its report; one ilc-step from the simulator's logs equals iteration 1.
check
if "$TAKT" ilc "$EXAMPLES/cubic_linear.toml" --iterations 1 --out "$work/ilc" 2>"$work/err"; then
  grep -q '"converged": true' "$work/ilc/ilc.json" || fail "ilc: not converged"
  head -n 1 "$work/ilc/input.csv" | grep -q '^t,position$' || fail "ilc: input.csv header"
  "$TAKT" simulate "$EXAMPLES/cubic_linear.toml" --out "$work/log" >/dev/null
  awk -F, 'NR == 1 { print "t,position"; next } { print $1 "," $2 }' "$work/log/timeseries.csv" >"$work/ref.csv"
  awk -F, 'NR == 1 { print "t,position"; next } { print $1 "," $3 }' "$work/log/timeseries.csv" >"$work/enc.csv"
  "$TAKT" ilc-step --reference "$work/ref.csv" --input "$work/ref.csv" --measured "$work/enc.csv" \
    --out "$work/next.csv" 2>"$work/err" || fail "ilc-step: $(cat "$work/err")"
  paste -d, "$work/next.csv" "$work/ilc/input.csv" | awk -F, 'NR > 1 { d = $2 - $4; if (d < 0) d = -d; if (d > m) m = d }
    END { exit !(m < 1e-9) }' || fail "ilc-step differs from iteration 1 of takt ilc"
else
  fail "ilc: $(cat "$work/err")"
fi
check
head -n 100 "$work/enc.csv" >"$work/enc_short.csv"
"$TAKT" ilc-step --reference "$work/ref.csv" --input "$work/ref.csv" --measured "$work/enc_short.csv" \
  --out "$work/next2.csv" 2>"$work/err"
[ $? -eq 2 ] && grep -q "time grids differ" "$work/err" && [ ! -e "$work/next2.csv" ] || fail "ilc-step: mismatched grids: $(cat "$work/err")"
check
"$TAKT" ilc "$EXAMPLES/cubic_linear.toml" --gain -1 --out "$work/ilc_bad" 2>"$work/err"
[ $? -eq 2 ] && grep -q '^error: --gain' "$work/err" || fail "ilc: negative gain: $(cat "$work/err")"

# A shaped design: best.toml carries the [shaper] table, and every command reads it back with the
# summary's figures.
check
sed -e 's/^generations = 150/generations = 20/' -e 's/^population = 100/population = 24/' \
  -e "s|^robot = .*|robot = \"$EXAMPLES/robot_3s_window.toml\"|" "$EXAMPLES/design_shaped.toml" >"$work/shaped.toml"
if "$TAKT" design "$work/shaped.toml" --out "$work/shaped" 2>"$work/err"; then
  best="$work/shaped/best.toml"
  grep -q '^\[shaper\]' "$best" || fail "shaped design: best.toml has no [shaper] table"
  grep -q '"profile": "trapezoid"' "$work/shaped/summary.json" || fail "shaped design: summary names no profile"
  kind=$(sed -n 's/^kind = "\(.*\)"/\1/p' "$best" | tail -n 1)
  grep -q "\"kind\": \"$kind\"" "$work/shaped/summary.json" || fail "shaped design: summary's shaper is not best.toml's ($kind)"
  travel=$(tail -n 1 "$work/shaped/pareto.csv" | awk -F, '{ print $NF }')
  back=$("$TAKT" evaluate "$best" | sed -n 's/^  "travel_time": *\([0-9.e+-]*\).*/\1/p')
  awk -v a="$travel" -v b="$back" 'BEGIN { exit !(a - b < 1e-12 && b - a < 1e-12) }' ||
    fail "shaped design: best.toml evaluates to $back s, pareto.csv says $travel s"
  "$TAKT" sample "$best" --rate 1000 --out "$work/shaped.csv" || fail "shaped design: best.toml does not sample"
  "$TAKT" simulate "$best" --robot "$EXAMPLES/robot_3s_window.toml" >"$work/shaped_sim.json" ||
    fail "shaped design: best.toml does not simulate"
  grep -q '"settled": true' "$work/shaped_sim.json" || fail "shaped design: best.toml does not settle in 3 s"
  "$TAKT" export "$best" --format pvt --out "$work/shaped_knots.csv" 2>/dev/null ||
    fail "shaped design: best.toml does not export"
else
  fail "shaped design: $(cat "$work/err")"
fi

# A coordinated move: evaluate's keys, sample's header and last row, a design that beats the axes one by one.
check
if out=$("$TAKT" evaluate "$EXAMPLES/move.toml" 2>"$work/err"); then
  for key in kind travel_time sync axes start_time peak_wafer_acceleration peak_wafer_acceleration_time \
             slip_limit min_slip_margin slip_ok; do
    grep -q "\"$key\":" <<<"$out" || fail "evaluate move: no key $key"
  done
  grep -q '"kind": "move"' <<<"$out" || fail "evaluate move: kind"
else
  fail "evaluate move: $(cat "$work/err")"
fi
check
if "$TAKT" sample "$EXAMPLES/move.toml" --rate 1000 --out "$work/move.csv" --sidecar 2>"$work/err"; then
  header="t,r,theta,z,r_velocity,theta_velocity,z_velocity,r_acceleration,theta_acceleration,z_acceleration,wafer_x,wafer_y,wafer_acceleration,slip_margin"
  [ "$(head -n 1 "$work/move.csv")" = "$header" ] || fail "sample move header: $(head -n 1 "$work/move.csv")"
  [ "$(tail -n 1 "$work/move.csv" | cut -d, -f2-4)" = "350,1.5707963267948966,8" ] ||
    fail "sample move last row: $(tail -n 1 "$work/move.csv")"
  grep -q '"sha256"' "$work/move.csv.json" || fail "sample move sidecar"
else
  fail "sample move: $(cat "$work/err")"
fi
check
if "$TAKT" design "$EXAMPLES/move_design.toml" --out "$work/move_design" 2>"$work/err"; then
  summary="$work/move_design/summary.json"
  for key in travel_time sequential_time synchronized_time saving_percent min_slip_margin evaluations wall_time seed \
             sequential_order; do
    grep -q "\"$key\":" "$summary" || fail "move design: no key $key"
  done
  saving=$(sed -n 's/.*"saving_percent": *\([0-9.]*\).*/\1/p' "$summary")
  awk -v s="$saving" 'BEGIN { exit !(s >= 25) }' || fail "move design saving $saving % (target 25 %)"
  designed=$(sed -n 's/.*"travel_time": *\([0-9.]*\).*/\1/p' "$summary" | head -n 1)
  back=$("$TAKT" evaluate "$work/move_design/best.toml" | sed -n 's/^  "travel_time": *\([0-9.]*\).*/\1/p')
  [ "$designed" = "$back" ] || fail "move design: best.toml evaluates to $back s, the summary says $designed s"
  "$TAKT" evaluate "$work/move_design/best.toml" | grep -q '"slip_ok": true' || fail "move design: best.toml slips"
else
  fail "design move: $(cat "$work/err")"
fi

# Bad options.
check
"$TAKT" sample "$EXAMPLES/cubic_linear.toml" --rate -5 --out "$work/x.csv" 2>"$work/err"
[ $? -eq 2 ] && grep -q '^error: --rate' "$work/err" && [ ! -e "$work/x.csv" ] || fail "negative rate: $(cat "$work/err")"
check
"$TAKT" sample "$EXAMPLES/cubic_linear.toml" --rate 1000 --out "$work/no/such/dir/x.csv" 2>"$work/err"
[ $? -eq 2 ] && grep -q '^error: --out' "$work/err" || fail "missing folder: $(cat "$work/err")"
check
"$TAKT" frobnicate 2>"$work/err"
[ $? -eq 2 ] && grep -q '^error:' "$work/err" || fail "unknown command: $(cat "$work/err")"
check
"$TAKT" --help >/dev/null && "$TAKT" sample --help | grep -q -- '--rate' || fail "help"
# `takt --help` fits an 80-column terminal: each subcommand on one line, its summary; the details
# in `takt COMMAND --help`, wrapped.
check
"$TAKT" --help >"$work/help"
long=$(awk 'length($0) > 80' "$work/help")
[ -z "$long" ] || fail "takt --help has lines over 80 columns: $(head -c 200 <<<"$long")"
for command in evaluate sample check export design simulate spectrum modal ilc ilc-step rsm study transfer cycle calibrate; do
  [ "$(grep -c "^  $command  " "$work/help")" -eq 1 ] || fail "takt --help does not list $command on one line"
  "$TAKT" "$command" --help >"$work/command-help" || fail "takt $command --help"
  [ -z "$(awk 'length($0) > 80 && !/^  /' "$work/command-help")" ] || fail "takt $command --help: description not wrapped"
done
grep -q "^  check  *Verify an exported trajectory before a controller loads it$" "$work/help" ||
  fail "takt --help: check's summary: $(grep '^  check' "$work/help")"
"$TAKT" check --help | grep -q "SHA-256" || fail "takt check --help lacks its details"

echo "$((checks - failures)) passed, $failures failed"
[ "$failures" -eq 0 ]
