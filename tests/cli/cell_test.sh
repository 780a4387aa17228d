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
  # The same motion held against a frog-leg arm's motors (docs/cell-spec.md, "Kinematics"): the
  # motor columns map back through the linkage and are each other's derivatives; evaluate's least
  # fold is where r is largest (r = c + 2L·cos β), each limit ratio its peaks over the file's motor
  # limits (2 rad/s, 12 rad/s², 200 rad/s³); a polar cell gives null motor keys.
  frog="$EXAMPLES/cell_frogleg.toml"
  "$TAKT" sample "$work/t/transfer.toml" --cell "$frog" --rate 10000 --out "$work/motors.csv" ||
    fail "sample --cell"
  cmp -s <(cut -d, -f1-14 "$work/motors.csv") "$work/t/trajectory.csv" || fail "sample --cell: other move columns"
  python3 "$HERE/check_motor_columns.py" "$frog" "$work/motors.csv" >"$work/check" ||
    fail "motor columns: $(cat "$work/check")"
  "$TAKT" evaluate "$work/t/transfer.toml" --cell "$frog" >"$work/motors.json" || fail "evaluate --cell"
  [ "$(json "$work/motors.json" "abs(d['min_fold'] - __import__('math').acos((700.0 - 100.0) / 640.0)) < 1e-12 and sorted(d['motors']) == ['1', '2'] and all(abs(m['limit_ratio'] - max(m['peak_velocity'] / 2.0, m['peak_acceleration'] / 12.0, m['peak_jerk'] / 200.0)) < 1e-12 for m in d['motors'].values()) and d['motor_limits_ok'] == all(m['limit_ratio'] <= 1 for m in d['motors'].values())")" = True ] ||
    fail "evaluate --cell: $(json "$work/motors.json" "(d['min_fold'], d['motors'], d['motor_limits_ok'])")"
  "$TAKT" evaluate "$work/t/transfer.toml" --cell "$cell" >"$work/polar.json" || fail "evaluate --cell on the polar cell"
  [ "$(json "$work/polar.json" "(d['motors'], d['motor_limits_ok'], d['min_fold'])")" = "(None, None, None)" ] ||
    fail "evaluate --cell polar: motor keys"
  # Links of 290 mm reach 677 mm: the chamber (700 mm) where the motion starts is beyond it.
  sed 's/^upper_arm = 320.0 /upper_arm = 290.0 /; s/^forearm = 320.0 /forearm = 290.0 /; s/^radius = 700.0/radius = 660.0/' \
    "$frog" >"$work/short_arm.toml"
  "$TAKT" evaluate "$work/t/transfer.toml" --cell "$work/short_arm.toml" >/dev/null 2>"$work/err"
  [ $? -eq 2 ] && grep -q "transfer.toml: motion: r leaves the frog-leg arm's reach at t = 0 s" "$work/err" ||
    fail "evaluate --cell beyond the reach: $(cat "$work/err")"
  # The checker refuses rows that break a rule: θ turning while the blade is still in the chamber.
  awk -F, 'BEGIN { OFS = "," } NR > 1 && NR < 50 { $3 = 3.2 } { print }' "$work/t/trajectory.csv" >"$work/bad.csv"
  python3 "$HERE/check_transfer.py" "$cell" "$work/bad.csv" chamber foup >/dev/null &&
    fail "check_transfer.py accepts θ moving inside the chamber"
else
  fail "transfer: $(cat "$work/err")"
fi

# On the frog-leg the design keeps the motors: the rows of trajectory.csv alone map back through the
# linkage and their differences stay within the motor limits; the summary holds the references (the
# design is never slower than the scaled polar one, nor its travel faster than its curve allows).
check
frog="$EXAMPLES/cell_frogleg.toml"
tiny=(--population 8 --generations 6 --threads 2)
if "$TAKT" transfer "$frog" --from foup --to aligner --out "$work/f" "${tiny[@]}" 2>"$work/err"; then
  python3 "$HERE/check_motor_columns.py" "$frog" "$work/f/trajectory.csv" --limits >"$work/check" ||
    fail "frog-leg transfer rows: $(cat "$work/check")"
  python3 "$HERE/check_transfer.py" "$frog" "$work/f/trajectory.csv" foup aligner >"$work/check" ||
    fail "frog-leg transfer rules: $(cat "$work/check")"
  [ "$(json "$work/f/summary.json" "d['motor_limit_ratio'] <= 1 + 1e-6 and d['scaled_polar_factor'] >= 1 and d['transfer_time'] <= d['scaled_polar_time'] and abs(d['arm_saving_percent'] - 100 * (1 - d['transfer_time'] / d['scaled_polar_time'])) < 1e-9 and d['travel_time'] >= d['path_lower_bound'] * (1 - 1e-3) and abs(d['min_fold'] - __import__('math').acos(560.0 / 640.0)) < 1e-12")" = True ] ||
    fail "frog-leg summary: $(json "$work/f/summary.json" "[(k, d.get(k)) for k in ('motor_limit_ratio', 'scaled_polar_factor', 'scaled_polar_time', 'arm_saving_percent', 'path_lower_bound', 'min_fold')]")"
  "$TAKT" simulate "$work/f/transfer.toml" --cell "$frog" >"$work/fsim.json" || fail "simulate --cell frog-leg"
  [ "$(json "$work/fsim.json" "d['motor_limits_ok']")" = True ] || fail "simulate --cell frog-leg: motors"
else
  fail "frog-leg transfer: $(cat "$work/err")"
fi
check
if "$TAKT" cycle "$frog" --route foup,aligner --out "$work/fc" "${tiny[@]}" 2>"$work/err"; then
  python3 "$HERE/check_motor_columns.py" "$frog" "$work/fc/cycle.csv" --limits >"$work/check" ||
    fail "frog-leg cycle rows: $(cat "$work/check")"
  [ "$(json "$work/fc/cycle.json" "all(l['motor_limit_ratio'] <= 1 + 1e-6 for l in d['legs']) and all(l['transfer_time'] <= l['scaled_polar_time'] for l in d['legs'] if 'scaled_polar_time' in l)")" = True ] ||
    fail "frog-leg cycle legs: $(json "$work/fc/cycle.json" "[(l.get('motor_limit_ratio'), l.get('scaled_polar_time')) for l in d['legs']]")"
else
  fail "frog-leg cycle: $(cat "$work/err")"
fi

# A window of 1 s: the sequential transfer loadlock → chamber rings past it, the design does not. The
# reference is reported as missing, never blocks the design.
check
sed 's/^window = [0-9.]*/window = 1.0/' "$cell" >"$work/short.toml"
grep -q '^window = 1.0' "$work/short.toml" || fail "short window: examples/cell.toml has no window line"
if "$TAKT" transfer "$work/short.toml" --from loadlock --to chamber --out "$work/s" "${quick[@]}" 2>"$work/err"; then
  [ "$(json "$work/s/summary.json" "(d['sequential_time'], d['sequential']['transfer_time'], d['sequential']['settling_time'], d['saving_basis'])")" = \
    "(None, None, None, 'sequential_travel_time')" ] || fail "short window: $(cat "$work/s/summary.json")"
  [ "$(json "$work/s/summary.json" "'1 s after the sequential transfer loadlock' in d['sequential']['not_settled'] and d['sequential']['residual_peak'] > 0")" = True ] ||
    fail "short window: not_settled $(json "$work/s/summary.json" "d['sequential']")"
  [ "$(json "$work/s/summary.json" "abs(d['saving_percent'] - 100 * (1 - d['transfer_time'] / d['sequential']['travel_time'])) < 1e-9 and d['settling_time'] <= 1.0 and d['keep_out_ok']")" = True ] ||
    fail "short window: saving or settling $(json "$work/s/summary.json" "(d['saving_percent'], d['settling_time'])")"
  python3 "$HERE/check_transfer.py" "$work/short.toml" "$work/s/trajectory.csv" loadlock chamber >"$work/check" ||
    fail "short window rows: $(cat "$work/check")"
else
  fail "short window: transfer refused: $(cat "$work/err")"
fi
if "$TAKT" cycle "$work/short.toml" --route loadlock,chamber,loadlock --out "$work/sc" "${quick[@]}" 2>"$work/err"; then
  [ "$(json "$work/sc/cycle.json" "d['sequential_robot_cycle_time'] is None and d['legs'][0]['sequential_time'] is None and d['robot_cycle_time'] > 0")" = True ] ||
    fail "short window: cycle $(json "$work/sc/cycle.json" "(d['sequential_robot_cycle_time'], d['legs'][0])")"
else
  fail "short window: cycle refused: $(cat "$work/err")"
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

# A cluster tool: parallel etch chambers behind slit valves with a residency limit, served by the
# backward and the swap sequence (`auto` weighs both). gantt.csv checked against the cell file and
# cycle.csv by a separate reader; the closed forms from the cycle's own legs; the swap sequence's rows
# (both wafers' margins, one blade at a time in a station) by the swap's reader. The cluster's runs
# here simulate the robot at 1 kHz (the rules are the same, the rows and the runs ten times fewer) and
# search one generation: the sequences' rules and schedules are under test, not the legs' quality.
least=(--population 8 --generations 1 --threads 2)
check
sed 's/^rate = .*/rate = 1000.0/' "$EXAMPLES/cluster.toml" >"$work/cluster.toml"
if "$TAKT" cycle "$work/cluster.toml" --route foup,aligner,etch,cool,foup --sequence auto --out "$work/k" "${least[@]}" 2>"$work/err"; then
  for f in cycle.json cycle.csv gantt.csv gantt.svg; do [ -s "$work/k/$f" ] || fail "cluster: no $f"; done
  python3 "$HERE/check_gantt.py" "$work/cluster.toml" "$work/k" >"$work/check" 2>&1 || fail "cluster gantt: $(tail -1 "$work/check")"
  python3 "$HERE/check_swap_cycle.py" "$work/cluster.toml" "$work/k/cycle.json" >"$work/check" 2>&1 || fail "cluster swap cycle: $(tail -1 "$work/check")"
  python3 "$HERE/check_swap.py" "$work/cluster.toml" "$work/k/cycle.csv" --cycle >"$work/check" 2>&1 || fail "cluster swap rows: $(tail -1 "$work/check")"
  [ "$(json "$work/k/cycle.json" "(d['sequence'], d['blades'], d['wafers_per_period'], d['bottleneck'], d['residency_ok'], d['steps'][2]['chambers'])")" = \
    "('swap', 2, 2, 'etch', True, 2)" ] || fail "cluster: $(json "$work/k/cycle.json" "(d['sequence'], d['wafers_per_period'], d['bottleneck'])")"
  [ "$(json "$work/k/cycle.json" "d['sequences']['swap']['cycle_time'] == d['cycle_time'] < d['sequences']['backward']['cycle_time']")" = True ] ||
    fail "cluster: auto $(json "$work/k/cycle.json" "d['sequences']")"
  grep -q '<svg' "$work/k/gantt.svg" && grep -q '>pm2<' "$work/k/gantt.svg" || fail "cluster: gantt.svg lacks its rows"
else
  fail "cluster cycle: $(cat "$work/err")"
fi
check
if "$TAKT" cycle "$work/cluster.toml" --route foup,aligner,etch,cool,foup --out "$work/kb" "${least[@]}" 2>"$work/err"; then
  python3 "$HERE/check_gantt.py" "$work/cluster.toml" "$work/kb" >"$work/check" 2>&1 || fail "cluster backward gantt: $(tail -1 "$work/check")"
  [ "$(json "$work/kb/cycle.json" "abs(d['cycle_time'] - max(sum(l['transfer_time'] for l in d['legs']) / 2, max(s['workload'] for s in d['steps']))) < 1e-9 and abs(d['steps'][2]['workload'] - (60 + d['steps'][2]['robot_work']) / 2) < 1e-9 and d['sequence'] == 'backward'")" = True ] ||
    fail "cluster: the closed form $(json "$work/kb/cycle.json" "(d['cycle_time'], [s['workload'] for s in d['steps']])")"
else
  fail "cluster backward cycle: $(cat "$work/err")"
fi
# Without its residency limits the fast etch leaves the robot pacing the swap sequence: its closed form.
check
grep -v '^max_wait' "$EXAMPLES/cluster_fast.toml" | sed 's/^rate = .*/rate = 1000.0/' >"$work/fast.toml"
if "$TAKT" cycle "$work/fast.toml" --route foup,aligner,etch,cool,foup --sequence swap --out "$work/kr" "${least[@]}" 2>"$work/err"; then
  python3 "$HERE/check_swap_cycle.py" "$work/fast.toml" "$work/kr/cycle.json" >"$work/check" 2>&1 || fail "robot-bound swap cycle: $(tail -1 "$work/check")"
  [ "$(json "$work/kr/cycle.json" "d['bottleneck']")" = robot ] || fail "robot-bound swap cycle: $(json "$work/kr/cycle.json" "d['bottleneck']")"
else
  fail "robot-bound swap cycle: $(cat "$work/err")"
fi
# A dual-blade swap at an etch chamber: its rows checked by a separate reader against the cell file.
check
if "$TAKT" swap "$work/cluster.toml" --station pm1 --out "$work/swap" "${least[@]}" 2>"$work/err"; then
  for f in summary.json trajectory.csv swap.toml; do [ -s "$work/swap/$f" ] || fail "swap: no $f"; done
  python3 "$HERE/check_swap.py" "$work/cluster.toml" "$work/swap/trajectory.csv" pm1 >"$work/check" 2>&1 ||
    fail "swap rows: $(tail -1 "$work/check")"
  [ "$(json "$work/swap/summary.json" "d['keep_out_ok'] and d['swap_time'] <= d['sequential_time'] and min(d['min_slip_margin'].values()) >= 1.2 - 1e-9")" = True ] ||
    fail "swap: $(json "$work/swap/summary.json" "(d['swap_time'], d['sequential_time'], d['min_slip_margin'])")"
  grep -q '^\[\[axis.r_B.segment\]\]' "$work/swap/swap.toml" && grep -q '^r_A = ' "$work/swap/swap.toml" || fail "swap.toml: no r_A, r_B axes"
  # swap.toml reads back: sampled at the arm's rate it is trajectory.csv to the byte, and its figures
  # are the summary's.
  "$TAKT" sample "$work/swap/swap.toml" --rate 1000 --out "$work/swap/back.csv" 2>"$work/err" &&
    cmp -s "$work/swap/back.csv" "$work/swap/trajectory.csv" || fail "swap.toml sampled: $(cat "$work/err")"
  "$TAKT" evaluate "$work/swap/swap.toml" >"$work/swap/evaluate.json" 2>"$work/err" || fail "swap.toml evaluated: $(cat "$work/err")"
  [ "$(python3 -c "import json, sys; e, s = (json.load(open(f)) for f in sys.argv[1:]); print(e['duration'] == s['swap_time'] and all(e['blades'][b]['carried_min_slip_margin'] == s['min_slip_margin'][b] for b in 'AB'))" "$work/swap/evaluate.json" "$work/swap/summary.json")" = True ] ||
    fail "swap.toml's figures: $(cat "$work/swap/evaluate.json" | head -c 300)"
  "$TAKT" simulate "$work/swap/swap.toml" --cell "$work/cluster.toml" 2>"$work/err" >/dev/null
  [ $? -eq 2 ] && grep -q 'start.r_A: a dual-blade' "$work/err" || fail "simulate on swap.toml: $(cat "$work/err")"
else
  fail "swap: $(cat "$work/err")"
fi
check
"$TAKT" swap "$cell" --station chamber --out "$work/swap1" "${least[@]}" 2>"$work/err"
[ $? -eq 2 ] && grep -q -- '--station: a swap needs a robot with two blades' "$work/err" && [ ! -e "$work/swap1" ] ||
  fail "swap on one blade: $(cat "$work/err")"

# A lot of 6 through the cluster: every wafer through every step in order, one thing at a time.
check
route=foup,aligner,etch,cool,foup
if "$TAKT" lot "$work/cluster.toml" --route "$route" --wafers 6 --out "$work/lot" "${least[@]}" 2>"$work/err"; then
  python3 "$HERE/check_gantt.py" "$work/cluster.toml" "$work/lot" --lot "$route" >"$work/check" 2>&1 ||
    fail "lot gantt: $(tail -1 "$work/check")"
  [ "$(json "$work/lot/lot.json" "(d['lot_size'], len(d['wafers']), abs(d['wafers_per_hour'] - 3600 * 6 / d['makespan']) < 1e-9, d['makespan'] == d['wafers'][-1]['end'])")" = \
    "(6, 6, True, True)" ] || fail "lot: $(json "$work/lot/lot.json" "(d['lot_size'], d['makespan'])")"
else
  fail "lot: $(cat "$work/err")"
fi
# The same lot in the swap sequence: its start-up picks and its drain places alone.
check
if "$TAKT" lot "$work/cluster.toml" --route "$route" --wafers 6 --sequence swap --out "$work/lots" "${least[@]}" 2>"$work/err"; then
  python3 "$HERE/check_gantt.py" "$work/cluster.toml" "$work/lots" --lot "$route" >"$work/check" 2>&1 ||
    fail "swap lot gantt: $(tail -1 "$work/check")"
  [ "$(json "$work/lots/lot.json" "(d['sequence'], len(d['wafers']), d['makespan'] == d['wafers'][-1]['end'], d['legs'][0].get('half'), d['legs'][-1].get('half'))")" = \
    "('swap', 6, True, 'pick', 'place')" ] || fail "swap lot: $(json "$work/lots/lot.json" "(d['sequence'], d['makespan'])")"
else
  fail "swap lot: $(cat "$work/err")"
fi
# At a 5 s limit the fast etch leaves each processed wafer waiting longer in either sequence: an error
# naming the limit and both sequences' least waits, nothing written.
check
sed -e 's/^max_wait = .*/max_wait = 5.0/' -e 's/^rate = .*/rate = 1000.0/' "$EXAMPLES/cluster_fast.toml" >"$work/fast5.toml"
"$TAKT" cycle "$work/fast5.toml" --route foup,aligner,etch,cool,foup --sequence auto --out "$work/kf" --population 8 --generations 2 2>"$work/err"
[ $? -eq 2 ] && grep -q 'max_wait = 5 s is kept by no schedule .*(backward); station.*(swap)$' "$work/err" && [ ! -e "$work/kf" ] ||
  fail "cluster_fast: $(cat "$work/err")"

# One mode of constant frequency, θ and z still: a radial move on the cell's arm is the one-axis
# simulation of the same profile on the same robot (noise-free, so that both settle alike).
check
cat >"$work/robot.toml" <<'TOML'
rate = 10000
[servo]
kind = "p"
position_gain = 60.0
motor_time_constant = 0.005
[[mode]]
frequency = 12.1
damping = 0.02
gain = 0.0041
[sensor]
noise = 0.0
[settling]
band = 0.05
window = 3.0
repeats = 1
TOML
sed -e '/^\[\[robot.mode\]\]/,/^gain/d' -e 's/^window = .*/window = 3.0/' "$cell" >"$work/one_mode.toml"
cat >>"$work/one_mode.toml" <<'TOML'
[[robot.mode]]
direction = "radial"
frequency = 12.1
damping = 0.02
gain = 0.0041
TOML
{ echo 'kind = "move"'; echo 'sync = "none"'; echo '[start]'; echo 'r = 300.0'; echo '[target]'; echo 'r = 980.0'
  echo '[axis.r]'; echo 'kind = "time-optimal"'
  grep -v '^#' "$EXAMPLES/time_optimal_linear.toml" | grep -v '^kind\|^distance' | sed 's/^\[limits\]/[axis.r.limits]/'
} >"$work/radial.toml"
if one=$("$TAKT" simulate "$EXAMPLES/time_optimal_linear.toml" --robot "$work/robot.toml" 2>"$work/err") &&
   arm=$("$TAKT" simulate "$work/radial.toml" --cell "$work/one_mode.toml" 2>>"$work/err"); then
  python3 - "$one" "$arm" <<'PY' || fail "simulate --cell differs from simulate on a radial move"
import json, sys
one, arm = json.loads(sys.argv[1]), json.loads(sys.argv[2])
assert abs(one["travel_time"] - arm["travel_time"]) < 1e-12, (one["travel_time"], arm["travel_time"])
assert abs(one["settling_time"] - arm["settling_time"]) < 1e-9, (one["settling_time"], arm["settling_time"])
assert abs(one["residual_peak"] - arm["residual"]["radial"]) < 1e-9 * one["residual_peak"] + 1e-12
assert abs(one["max_tracking_error"] - arm["max_tracking_error"]["r"]) < 1e-9
PY
else
  fail "simulate on the robot or the cell: $(cat "$work/err")"
fi

# Bad options name the option, exit 2, and write nothing.
for args in "transfer --from foup --to nowhere" "transfer --from foup --to foup" \
            "cycle --route foup" "cycle --route foup,attic" "transfer --from foup --to aligner --population 10" \
            "cycle --route foup,aligner,foup --sequence swap" "cycle --route foup,aligner,foup --sequence sideways" \
            "lot --route foup,aligner,foup --sequence swap" \
            "lot --route foup,aligner,foup --wafers 0" "lot --route foup,attic"; do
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
