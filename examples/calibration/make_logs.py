"""Writes the example's logs: the machine (machine.toml) simulated by `takt simulate` on three of the
examples' profiles, with Gaussian noise added to the encoder (1 um rms) and the laser (2 um rms), and
three impact tests of its mode (free decays, 2 kHz, 2 um noise).
usage: python3 make_logs.py TAKT   (run in this folder; numpy needed)
"""
import csv
import math
import pathlib
import subprocess
import sys
import tempfile

import numpy as np

ENCODER_NOISE = 0.001  # [mm]
LASER_NOISE = 0.002  # [mm]
RUNS = {"run1.csv": "quintic_linear.toml", "run2.csv": "time_optimal_linear.toml",
        "run3.csv": "quintic_cubic_linear.toml"}
MODE = (10.5, 0.035)  # the machine's [Hz], damping


def log_run(takt, profile, out, rng):
    with tempfile.TemporaryDirectory() as tmp:
        subprocess.run([takt, "simulate", f"../{profile}", "--robot", "machine.toml", "--out", tmp],
                       check=True, stdout=subprocess.DEVNULL)
        rows = list(csv.DictReader(open(pathlib.Path(tmp) / "timeseries.csv")))
    with open(out, "w") as f:
        f.write("t,encoder,laser\n")
        for r in rows:
            encoder = float(r["encoder"]) + ENCODER_NOISE * rng.standard_normal()
            laser = float(r["tip"]) + LASER_NOISE * rng.standard_normal()
            f.write(f"{float(r['t']):.3f},{encoder:.6f},{laser:.6f}\n")


def log_impact(out, rng, amplitude, phase):
    f_n, zeta = MODE
    w = 2 * math.pi * f_n
    wd = w * math.sqrt(1 - zeta * zeta)
    with open(out, "w") as f:
        f.write("t,z\n")
        for k in range(3000):
            t = k / 2000.0
            s = t - 0.1
            z = amplitude * math.exp(-zeta * w * s) * math.sin(wd * s + phase) if s >= 0 else 0.0
            f.write(f"{t:.4f},{z + LASER_NOISE * rng.standard_normal():.6f}\n")


def main():
    takt = sys.argv[1]
    rng = np.random.default_rng(2157)
    for out, profile in RUNS.items():
        log_run(takt, profile, out, rng)
    for i, (amplitude, phase) in enumerate([(0.40, 0.3), (0.35, 1.1), (0.45, 2.0)], start=1):
        log_impact(f"impact{i}.csv", rng, amplitude, phase)


if __name__ == "__main__":
    main()
