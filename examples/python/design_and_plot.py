"""Design the cubic Bezier profile of the paper's 680 mm move, then plot its Pareto front with the
knee, and the knee's velocity and acceleration, as one would in a notebook.

    PYTHONPATH=build/python python3 examples/python/design_and_plot.py [OUT.png]
"""
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # files, not windows: works over ssh and in CI
import matplotlib.pyplot as plt

import takt

here = Path(__file__).resolve().parent
design = takt.design(str(here.parent / "design_cubic_linear.toml"))
knee = design.knee
m = knee.metrics()
print(f"{len(design.front)} designs on the front; knee: T = {m['travel_time']:.4f} s, "
      f"peak jerk {m['peak_jerk']:.0f} mm/s^3, peak acceleration {m['peak_acceleration']:.0f} mm/s^2")

t_col, j_col = design.columns.index("travel_time"), design.columns.index("peak_jerk")
samples = knee.sample(1000.0)
fig, (front, motion) = plt.subplots(1, 2, figsize=(11, 4.2))
front.plot(design.front[:, t_col], design.front[:, j_col], ".", ms=3, label="strict Pareto front")
front.plot(m["travel_time"], m["peak_jerk"], "s", ms=9, label="knee")
front.set(xlabel="travel time [s]", ylabel="peak jerk [mm/s³]", yscale="log", title="Cubic Bezier design, 680 mm")
front.legend()
motion.plot(samples[:, 0], samples[:, 2], label="velocity [mm/s]")
motion.plot(samples[:, 0], samples[:, 3], label="acceleration [mm/s²]")
motion.set(xlabel="time [s]", title="The knee profile")
motion.legend()
fig.tight_layout()
out = sys.argv[1] if len(sys.argv) > 1 else "design_and_plot.png"
fig.savefig(out, dpi=120)
print(f"wrote {out}")
