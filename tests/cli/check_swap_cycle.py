"""Checks a swap sequence's cycle.json against the closed form of the cluster-tool literature, with
nothing of takt's code: each step's robot work from its own swap legs' times (a chamber stands empty
from the swap's start until its place; a valved one from the picking blade's entry until the placing
blade is out, and both valve strokes; a chamber's mean over its swaps, its step's busiest chamber's), T = max(the robot's legs / wafers, max over steps of
(p + work) / chambers), its bottleneck, and the swap sequence's order (docs/cell-spec.md, "Cycle").

usage: python3 check_swap_cycle.py CELL.toml cycle.json
"""
import json
import sys
import tomllib

TOL = 1e-9


def main(cell_path, cycle_path):
    with open(cell_path, "rb") as f:
        stations = {s["name"]: s for s in tomllib.load(f)["station"]}
    with open(cycle_path) as f:
        c = json.load(f)
    legs = c["legs"]
    assert c["sequence"] == "swap", c["sequence"]
    kinds = [leg["kind"] for leg in legs]
    assert kinds == ["swap", "carry"] * (len(legs) // 2), kinds
    for a, b in zip(legs, legs[1:] + legs[:1]):
        assert a["to"] == b["from"], (a, b)  # each carry leaves where the swap was, and ends at the next
    pickers = [leg["blade"] for leg in legs if leg["kind"] == "swap"]
    assert all(p != q for p, q in zip(pickers, pickers[1:])), f"the blades take turns picking: {pickers}"
    wafers = c["wafers_per_period"]
    robot = sum(leg["transfer_time"] for leg in legs) / wafers
    assert abs(robot - c["robot_cycle_time"]) < TOL, (robot, c["robot_cycle_time"])
    worst, bottleneck = robot, "robot"
    for step in c["steps"]:
        work = None
        for station in step["stations"]:
            # A chamber's swaps follow one another: its work is their mean (the blades take turns).
            valve = stations[station].get("valve_time", 0.0)
            w = [leg["transfer_time"] - leg["pick_entry_time"] + 2 * valve if valve > 0 else leg["place_time"]
                 for leg in legs if leg["kind"] == "swap" and leg["from"] == station]
            work = sum(w) / len(w) if work is None else max(work, sum(w) / len(w))
        assert work is not None and abs(work - step["robot_work"]) < TOL, (step["step"], work, step["robot_work"])
        load = (step["process_time"] + work) / len(step["stations"])
        assert abs(load - step["workload"]) < TOL, (step["step"], load, step["workload"])
        if load > worst:
            worst, bottleneck = load, step["step"]
    if c["residency_cost"] == 0:
        assert abs(worst - c["cycle_time"]) < TOL * worst, (worst, c["cycle_time"])
        assert bottleneck == c["bottleneck"], (bottleneck, c["bottleneck"])
    assert abs(c["period_time"] - wafers * c["cycle_time"]) < 1e-9 * c["period_time"]
    assert abs(c["wafers_per_hour"] - 3600 / c["cycle_time"]) < 1e-9
    print(f"swap cycle: ok ({bottleneck}, {c['cycle_time']} s)")


if __name__ == "__main__":
    main(*sys.argv[1:3])
