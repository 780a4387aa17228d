"""Build the paper's quintic-cubic Bezier profile and three comparators from keyword arguments,
simulate each on the built-in robot, and plot velocity and residual vibration side by side.

    PYTHONPATH=build/python python3 examples/python/compare_profiles.py [OUT.png]
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

import takt

limits = takt.slip_limits(friction_coefficient=0.21, tilt_accel_deg=0.03711, tilt_decel_deg=0.07433,
                          wafer_mass=0.128)
profiles = {
    "quintic-cubic Bezier (Table 9)": takt.bezier(
        distance=680.0, velocity=748.9721,
        accel={"degree": 5, "time": 0.4554, "ratios": [0.16, 0.24, 0.44]},
        decel={"degree": 3, "time": 0.7890, "ratios": [0.3972]}),
    "S-curve": takt.scurve(distance=680.0, velocity=647.8219, accel={"time": 1.0469, "jerk_fraction": 0.6667}),
    "time-optimal": takt.time_optimal(distance=680.0, velocity=800.0, acceleration=limits["acceleration"],
                                      deceleration=limits["deceleration"], jerk=2600.0),
}
profiles["time-optimal + ZV"] = takt.time_optimal(
    distance=680.0, velocity=800.0, acceleration=limits["acceleration"], deceleration=limits["deceleration"],
    jerk=2600.0, shaper={"kind": "zv", "frequency": 12.1, "damping": 0.02})

fig, (velocity, residual) = plt.subplots(1, 2, figsize=(11, 4.2))
for name, profile in profiles.items():
    sim = takt.simulate(profile, timeseries=True)
    settling = "not settled" if sim["settling_time"] is None else f"settles in {1000 * sim['settling_time']:.0f} ms"
    print(f"{name:32s} T = {profile.duration:.4f} s, {settling}")
    samples = profile.sample(1000.0)
    velocity.plot(samples[:, 0], samples[:, 2], label=name)
    series = sim["timeseries"]
    after = series[:, 0] >= profile.duration
    residual.plot(series[after, 0] - profile.duration, series[after, 4], label=name)
velocity.set(xlabel="time [s]", ylabel="velocity [mm/s]", title="Profiles, 680 mm")
residual.axhline(0.05, color="grey", ls=":")
residual.axhline(-0.05, color="grey", ls=":")
residual.set(xlabel="time after the move [s]", ylabel="tip [mm]", title="Residual vibration (±50 µm band)")
residual.legend(fontsize=8)
fig.tight_layout()
out = sys.argv[1] if len(sys.argv) > 1 else "compare_profiles.png"
fig.savefig(out, dpi=120)
print(f"wrote {out}")
