#!/usr/bin/env bash
# takt calibrate end to end on the example logs (examples/calibration/, made from machine.toml):
# fit.json's keys, the machine's numbers inside the 95 % intervals, the fitted robot file re-simulated by
# takt simulate reproducing the fitted residuals, and the same bytes on a rerun.
set -euo pipefail
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cal="$EXAMPLES/calibration"

"$TAKT" calibrate "$cal/runs.toml" --out "$work/fit" >"$work/stdout"
cmp "$work/stdout" "$work/fit/fit.json"
"$TAKT" calibrate "$cal/runs.toml" --out "$work/again" >/dev/null
cmp "$work/fit/fit.json" "$work/again/fit.json"
cmp "$work/fit/robot.toml" "$work/again/robot.toml"

# Each run re-simulated on the fitted robot file by the simulator proper.
i=0
for profile in quintic_linear time_optimal_linear quintic_cubic_linear; do
  i=$((i + 1))
  "$TAKT" simulate "$EXAMPLES/$profile.toml" --robot "$work/fit/robot.toml" --out "$work/sim$i" >/dev/null
done

python3 - "$work" "$cal" <<'PY'
import csv, json, math, sys, tomllib
work, cal = sys.argv[1], sys.argv[2]
fit = json.load(open(f"{work}/fit/fit.json"))
for key in ("parameters", "noise", "runs", "cost", "iterations", "converged", "identifiable",
            "unidentifiable_parameters"):
    assert key in fit, key
assert fit["converged"] and fit["identifiable"] and fit["unidentifiable_parameters"] == []
machine = tomllib.load(open(f"{cal}/machine.toml", "rb"))
truth = {"servo.position_gain": machine["servo"]["position_gain"],
         "servo.motor_time_constant": machine["servo"]["motor_time_constant"],
         "mode.frequency": machine["mode"][0]["frequency"], "mode.damping": machine["mode"][0]["damping"],
         "mode.gain": machine["mode"][0]["gain"]}
for name, value in truth.items():
    p = fit["parameters"][name]
    lo, hi = p["ci95"]
    assert lo <= value <= hi, (name, value, lo, hi)
    assert abs(p["value"] - value) < 3 * 1.96 * p["std_error"] + 1e-12, (name, p)
# The example's noise: 1 um on the encoder, 2 um on the laser.
assert abs(fit["noise"]["encoder"] - 0.001) < 1e-4 and abs(fit["noise"]["laser"] - 0.002) < 2e-4, fit["noise"]
robot = tomllib.load(open(f"{work}/fit/robot.toml", "rb"))
assert robot["sensor"]["noise"] == fit["noise"]["laser"]
for i, run in enumerate(fit["runs"], start=1):
    log = list(csv.DictReader(open(f"{cal}/run{i}.csv")))
    sim = list(csv.DictReader(open(f"{work}/sim{i}/timeseries.csv")))
    assert len(sim) == len(log), (len(sim), len(log))
    for channel, column in (("encoder", "encoder"), ("laser", "tip")):
        ssr = sum((float(s[column]) - float(l[channel])) ** 2 for s, l in zip(sim, log))
        rms = math.sqrt(ssr / len(log))
        assert abs(rms - run[f"{channel}_rms"]) <= 1e-9 * rms, (i, channel, rms, run)
print("calibrate: fit, intervals, re-simulated residuals and rerun agree")
PY
if command -v gnuplot >/dev/null; then
  for f in fit_run_1 fit_run_2 fit_run_3; do [ -s "$work/fit/$f.svg" ] && [ -s "$work/fit/$f.csv" ]; done
fi
