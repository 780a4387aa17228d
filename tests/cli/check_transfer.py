"""Checks a transfer's trajectory.csv against the cell's rules from the rows alone (docs/cell-spec.md):
the start and end states, r >= home_radius, theta and z at rest while the blade is inside a station,
r within a passed station's clearance where theta passes it, and the slip margin from the columns'
own values (a_r = r'' - r*theta'^2, a_theta = r*theta'' + 2*r'*theta') at least the safety factor.
Usage: check_transfer.py CELL.toml TRAJECTORY.csv FROM TO
"""
import csv
import math
import sys
import tomllib

GRAVITY = 9806.65  # [mm/s^2]
TOL = 1e-9


def station(cell, name):
    return next(s for s in cell["station"] if s["name"] == name)


def same_angle(a, b):
    return abs(math.remainder(a - b, 2 * math.pi)) <= TOL


def main(cell_path, csv_path, from_name, to_name):
    with open(cell_path, "rb") as f:
        cell = tomllib.load(f)
    a, b = station(cell, from_name), station(cell, to_name)
    home = cell["robot"]["home_radius"]
    wafer = cell.get("wafer", {})
    mu, sf = wafer.get("friction_coefficient", 0.21), wafer.get("safety_factor", 1.2)
    with open(csv_path) as f:
        rows = [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]
    errors = []

    def expect(ok, what):
        if not ok and len(errors) < 10:
            errors.append(what)

    first, last = rows[0], rows[-1]
    expect(abs(first["r"] - a["radius"]) <= TOL and same_angle(first["theta"], a["theta"]), "start not at " + from_name)
    expect(abs(first["z"] - (a.get("z", 0) + a.get("stroke", 0))) <= TOL, "start: the wafer is not lifted")
    expect(abs(last["r"] - b["radius"]) <= TOL and same_angle(last["theta"], b["theta"]), "end not at " + to_name)
    expect(abs(last["z"] - b.get("z", 0)) <= TOL, "end: the wafer is not placed")
    inside_a = next(i for i, r in enumerate(rows) if r["r"] <= a["clearance"] + TOL)
    inside_b = max(i for i, r in enumerate(rows) if r["r"] <= b["clearance"] + TOL)
    lifted_b = b.get("z", 0) + b.get("stroke", 0)
    theta0, theta1 = first["theta"], last["theta"]
    lo, hi = min(theta0, theta1), max(theta0, theta1)
    passed = []
    for s in cell["station"]:
        if s["name"] in (from_name, to_name):
            continue
        c = s["theta"] + 2 * math.pi * math.ceil((lo - s["theta"]) / (2 * math.pi))
        if lo + TOL < c < hi - TOL:
            passed.append((c, s))
    for i, row in enumerate(rows):
        t = row["t"]
        expect(row["r"] >= home - TOL, f"r below home_radius at t = {t}")
        if i < inside_a:
            expect(row["theta"] == theta0 and abs(row["z"] - first["z"]) <= TOL, f"theta or z moves inside {from_name} at t = {t}")
        if i > inside_b and row["r"] < b["radius"] - TOL:
            expect(same_angle(row["theta"], b["theta"]) and abs(row["z"] - lifted_b) <= TOL, f"theta or z moves inside {to_name} at t = {t}")
        if i > 0:
            before = rows[i - 1]
            for c, s in passed:
                if min(before["theta"], row["theta"]) <= c <= max(before["theta"], row["theta"]):
                    expect(max(before["r"], row["r"]) <= s["clearance"] + TOL, f"theta passes {s['name']} at r = {row['r']}")
        ar = row["r_acceleration"] - row["r"] * row["theta_velocity"] ** 2
        at = row["r"] * row["theta_acceleration"] + 2 * row["r_velocity"] * row["theta_velocity"]
        acc = math.hypot(ar, at)
        if acc > 0:
            margin = mu * (GRAVITY + row["z_acceleration"]) / acc
            expect(margin >= sf * (1 - 1e-6), f"slip margin {margin} < {sf} at t = {t}")
    if errors:
        print("\n".join(errors))
        return 1
    print(f"{len(rows)} rows keep the rules; {len(passed)} station(s) passed")
    return 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:5]))
