"""Checks a swap's trajectory.csv against the cell file with nothing of takt's code: the columns as
written, each carried wafer's acceleration and slip margin recomputed from the blade's own r and the
shared θ and z (and the margin ≥ the safety factor), one blade at a time beyond the station's
clearance, no blade pointing past a station beyond its clearance, θ and z still while a blade is in the station but for the strokes at its radius, the
ends where the swap starts and ends (docs/cell-spec.md, "takt swap").

A swap sequence's cycle.csv (STATION given as --cycle) is checked the same way at every station a
blade points at, without the ends.

usage: python3 check_swap.py CELL.toml trajectory.csv STATION|--cycle
"""
import csv
import math
import sys
import tomllib

HEADER = ("t,r_A,r_B,theta,z,r_A_velocity,r_B_velocity,theta_velocity,z_velocity,r_A_acceleration,"
          "r_B_acceleration,theta_acceleration,z_acceleration,wafer_A_acceleration,wafer_B_acceleration,"
          "slip_margin_A,slip_margin_B").split(",")
G = 9806.65  # [mm/s²]
TOL = 1e-6


def main(cell_path, csv_path, name):
    with open(cell_path, "rb") as f:
        cell = tomllib.load(f)
    cycle = name == "--cycle"
    home = cell["robot"]["home_radius"]
    blades = cell["robot"]["blade"]
    mu, sf = cell["wafer"]["friction_coefficient"], cell["wafer"]["safety_factor"]
    with open(csv_path, newline="") as f:
        reader = csv.reader(f)
        assert next(reader) == HEADER, "header"
        rows = [dict(zip(HEADER, map(float, r))) for r in reader]
    first, last = rows[0], rows[-1]
    assert abs(first["r_A"] - home) < TOL and abs(first["r_B"] - home) < TOL, "both blades start at home"
    if not cycle:
        station = next(s for s in cell["station"] if s["name"] == name)
        aim = station["theta"] - blades[1].get("angle", 0.0)
        assert abs(math.remainder(first["theta"] - aim, 2 * math.pi)) < 1e-9, "θ starts with B facing the station"
        assert abs(last["r_A"] - home) < TOL, "A ends at home with its wafer"
        assert abs(last["r_B"] - station["clearance"]) < TOL, "B ends back at the clearance"

    def facing(row, blade):
        """The station a blade points at: the swap's own one, or in a cycle the one it faces, if any."""
        if not cycle:
            return station
        for s in cell["station"]:
            if abs(math.remainder(row["theta"] + blade.get("angle", 0.0) - s["theta"], 2 * math.pi)) < 1e-6:
                return s
        return None

    carried = {"A": 0, "B": 0}
    for i, row in enumerate(rows):
        faced = {b: facing(row, blade) for b, blade in zip("AB", blades)}
        inside = [b for b in "AB" if faced[b] and row[f"r_{b}"] > faced[b]["clearance"] + TOL]
        names = {faced[b]["name"] for b in inside}
        assert len(inside) < 2 or len(names) > 1, f"both blades in {names} at t = {row['t']}"
        # θ and z still while a blade is in the station over a whole row step (rows are ticks: the rules
        # meet at instants between them)
        prev = rows[i - 1] if i > 0 else row
        inside_step = [b for b in inside if prev[f"r_{b}"] > faced[b]["clearance"] + TOL]
        if inside_step and i > 0:
            b = inside_step[0]
            station, name = faced[b], faced[b]["name"]
            assert abs(row["theta"] - prev["theta"]) < 1e-9, f"θ turns with blade {b} in {name} at t = {row['t']}"
            if abs(row["z"] - prev["z"]) > 1e-9:
                # at the station at one end of the row step at least (a stroke may end, and r start,
                # between two rows)
                assert abs(row[f"r_{b}"] - station["radius"]) < TOL or abs(prev[f"r_{b}"] - station["radius"]) < TOL, \
                    f"z moves with blade {b} short of the station at t = {row['t']}"
        if i > 0:
            prev = rows[i - 1]
            for b, blade in zip("AB", blades):
                reach = min(row[f"r_{b}"], prev[f"r_{b}"])  # beyond it the whole row step (rows are ticks)
                lo, hi = sorted((prev["theta"] + blade.get("angle", 0.0), row["theta"] + blade.get("angle", 0.0)))
                for s in cell["station"]:
                    at = s["theta"] + 2 * math.pi * math.ceil((lo - s["theta"]) / (2 * math.pi))
                    if hi > lo and at <= hi and reach > s["clearance"] + TOL:
                        raise AssertionError(f"blade {b} passes {s['name']} beyond its clearance at t = {row['t']}")
        for b in "AB":
            r, dr, ddr = row[f"r_{b}"], row[f"r_{b}_velocity"], row[f"r_{b}_acceleration"]
            w, dw = row["theta_velocity"], row["theta_acceleration"]
            a = math.hypot(ddr - r * w * w, r * dw + 2 * dr * w)
            if math.isinf(row[f"slip_margin_{b}"]) and row[f"wafer_{b}_acceleration"] == 0.0:
                continue  # no wafer, or one at rest
            carried[b] += 1
            assert abs(row[f"wafer_{b}_acceleration"] - a) <= 1e-6 * max(1.0, a), (b, row["t"], a)
            margin = mu * (G + row["z_acceleration"]) / a if a > 0 else math.inf
            assert margin >= sf * (1 - 1e-6), f"wafer {b} slips: margin {margin} at t = {row['t']}"
    assert carried["A"] > 0 and carried["B"] > 0, carried
    print("swap rows: ok")


if __name__ == "__main__":
    main(*sys.argv[1:4])
