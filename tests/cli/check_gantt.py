"""Checks a cycle's gantt.csv against the cell file and the cycle's own trajectory, with nothing of
takt's code: no resource does two things at once, every processed wafer's wait keeps its station's
max_wait, each chamber processes its process_time per wafer, and a valved chamber processes (and
works its valve) with the blade out of its clearance, read from cycle.csv (docs/cell-spec.md).

A lot's gantt (--lot ROUTE: its lot.json beside it, no trajectory) is checked the same way, and
every wafer processed at every step of the route between its first and last, in order.

usage: python3 check_gantt.py CELL.toml OUT_DIR [--lot STEP,STEP,...]
"""
import bisect
import csv
import json
import math
import sys
import tomllib

TOLERANCE = 1e-9  # [s]
ANGLE = 1e-6  # [rad] the blade points at a station
EDGE = 1e-3  # [s] the valve's instants are looked at this far inside (cycle.csv's rows are ticks)


def rows_of(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def main(cell_path, out, lot_route=None):
    with open(cell_path, "rb") as f:
        cell = tomllib.load(f)
    stations = {s["name"]: s for s in cell["station"]}
    # A dual-blade cycle's cycle.csv has each blade's r (r_A, r_B), the blade pointing along θ + angle.
    blades = {b["name"]: b.get("angle", 0.0) for b in cell["robot"].get("blade", [])}
    with open(f"{out}/{'lot' if lot_route else 'cycle'}.json") as f:
        cycle = json.load(f)
    period = cycle["makespan"] if lot_route else cycle["period_time"]
    gantt = rows_of(f"{out}/gantt.csv")
    assert list(gantt[0].keys()) == ["resource", "start", "end", "activity", "wafer"], gantt[0].keys()
    for g in gantt:
        g["start"], g["end"] = float(g["start"]), float(g["end"])
    if lot_route:
        # A lot ends as its last wafer is back; a dual-blade robot's placing blade then still leaves the
        # FOUP, within its last leg.
        robot_end = max(g["end"] for g in gantt if g["resource"] == "robot")
        last = max(l["transfer_time"] for l in cycle["legs"])
        assert period - TOLERANCE <= robot_end <= period + last, (robot_end, period)
    for g in gantt:
        end = robot_end if lot_route and g["resource"] == "robot" else period
        assert -TOLERANCE <= g["start"] <= g["end"] <= end + TOLERANCE, g
    by_resource = {}
    for g in gantt:
        by_resource.setdefault(g["resource"], []).append(g)
    for resource, acts in by_resource.items():
        acts.sort(key=lambda g: g["start"])
        for a, b in zip(acts, acts[1:]):
            assert a["end"] <= b["start"] + TOLERANCE, f"{resource} does two things at once: {a} {b}"
    robot = sum(g["end"] - g["start"] for g in by_resource["robot"])
    filled = robot_end if lot_route else period
    assert abs(robot - filled) < 1e-6, f"the robot's rows fill {robot} s of {filled} s"
    # Per wafer and station: its process time whole, its wait within the limit (rows split at the
    # period's end are joined again).
    spent = {}
    for g in gantt:
        if g["resource"] != "robot":
            key = (g["resource"], g["activity"], g["wafer"])
            spent[key] = spent.get(key, 0.0) + g["end"] - g["start"]
    for (station, activity, wafer), t in spent.items():
        s = stations[station]
        if activity == "process":
            assert abs(t - s.get("process_time", 0.0)) < 1e-6, (station, wafer, t)
        if activity == "wait" and "max_wait" in s:
            assert t <= s["max_wait"] + 1e-6, f"wafer {wafer} waits {t} s at {station} (max_wait {s['max_wait']})"
    if lot_route:
        check_visits(stations, lot_route, gantt, cycle["lot_size"])
    else:
        check_valves(stations, blades, cycle, by_resource, out)
    print("gantt: ok")


def check_visits(stations, route, gantt, wafers):
    """Every wafer is processed once at each step between the route's ends, in the route's order."""
    steps = [stations[g["resource"]].get("step", g["resource"]) for g in gantt if g["activity"] == "process"]
    visits = {}
    for g, step in zip([g for g in gantt if g["activity"] == "process"], steps):
        visits.setdefault(int(g["wafer"]), []).append((g["start"], step))
    middle = route[1:-1]
    assert sorted(visits) == list(range(1, wafers + 1)), sorted(visits)
    for wafer, v in visits.items():
        assert [step for _, step in sorted(v)] == middle, f"wafer {wafer} visits {sorted(v)}, not {middle}"


def check_valves(stations, blades, cycle, by_resource, out):
    """The blade is out of a valved station while its valve closes, it processes, and its valve opens."""
    legs = cycle["legs"]
    runs = [g for g in by_resource["robot"] if g["activity"] != "wait"]
    joined = []  # the robot's leg rows, those split at the period's end joined again
    for g in sorted(runs, key=lambda g: g["start"]):
        if joined and abs(joined[-1]["end"] - cycle["period_time"]) < TOLERANCE and g["start"] < TOLERANCE:
            continue
        joined.append(g)
    traj = rows_of(f"{out}/cycle.csv")
    times = [float(r["t"]) for r in traj]
    if "r_A" not in traj[0]:  # one blade's columns (a backward cycle)
        blades = {"": 0.0}

    def blade_in(station, t):
        # The leg the robot runs at t (the period's times), and its row of cycle.csv.
        for k, g in enumerate(sorted(joined, key=lambda g: g["start"])):
            end = g["start"] + legs[k]["transfer_time"]
            if g["start"] - TOLERANCE <= t <= end + TOLERANCE:
                local = legs[k]["start_time"] + (t - g["start"])
                i = min(bisect.bisect_left(times, local), len(times) - 1)
                theta, s = float(traj[i]["theta"]), stations[station]
                for name, angle in blades.items():
                    r = float(traj[i][f"r_{name}" if name else "r"])
                    toward = abs(math.remainder(theta + angle - s["theta"], 2 * math.pi)) < ANGLE
                    if toward and r > s["clearance"] + 1e-6:
                        return True
                return False
        return False  # the robot waits where its last leg left it: checked at that leg's end

    for station, s in stations.items():
        valve = s.get("valve_time", 0.0)
        if valve <= 0.0 or station not in by_resource:
            continue
        for g in by_resource[station]:
            if g["activity"] != "process":
                continue
            lo, hi = g["start"] - (valve if g["start"] > TOLERANCE else 0.0), g["end"] + valve
            lo, hi = lo + EDGE, hi - EDGE
            n = 200
            for j in range(n + 1):
                t = (lo + (hi - lo) * j / n) % cycle["period_time"]
                assert not blade_in(station, t), f"the blade is in {station} at t = {t} s, its valve shut"


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], sys.argv[4].split(",") if len(sys.argv) > 4 and sys.argv[3] == "--lot" else None)
