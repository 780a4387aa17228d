"""Checks the motor columns of a sampled move against the cell's linkage from the rows alone
(docs/cell-spec.md, "Kinematics"): the forward kinematics written out here maps motor1, motor2 back to
r and theta, and the motors' angle, velocity and acceleration columns are each other's derivatives
(central differences between neighbouring rows).
Usage: check_motor_columns.py CELL.toml TRAJECTORY.csv
"""
import csv
import math
import sys
import tomllib

POSITION_TOL = 1e-9  # [mm], [rad]
DERIVATIVE_SHARE = 1e-3  # of the column's largest magnitude


def forward(k, m1, m2):
    if k["kind"] == "scara":
        beta, theta = m2 / 2, m1 + m2 / 2
    else:
        beta, theta = (m1 - m2) / 2, (m1 + m2) / 2
    l1, l2, c, e = k["upper_arm"], k["forearm"], k["hand"], k.get("pin_offset", 0.0)
    return c + l1 * math.cos(beta) + math.sqrt(l2**2 - (l1 * math.sin(beta) - e) ** 2), theta


def main(cell_path, csv_path):
    with open(cell_path, "rb") as f:
        k = tomllib.load(f)["robot"]["kinematics"]
    with open(csv_path, newline="") as f:
        rows = [{key: float(v) for key, v in row.items()} for row in csv.DictReader(f)]
    problems = []
    for row in rows:
        r, theta = forward(k, row["motor1"], row["motor2"])
        if abs(r - row["r"]) > POSITION_TOL * max(1.0, row["r"]) or abs(theta - row["theta"]) > POSITION_TOL:
            problems.append(f"t = {row['t']}: motors give r, theta = {r}, {theta}")
    for motor in ("motor1", "motor2"):
        for low, high in ((motor, motor + "_velocity"), (motor + "_velocity", motor + "_acceleration")):
            scale = max(abs(row[high]) for row in rows) or 1.0
            for before, at, after in zip(rows, rows[1:], rows[2:-1]):  # the last row is off the grid
                slope = (after[low] - before[low]) / (after["t"] - before["t"])
                if abs(slope - at[high]) > DERIVATIVE_SHARE * scale:
                    problems.append(f"t = {at['t']}: d{low}/dt = {slope} against {high} = {at[high]}")
                    break
    if problems:
        print("\n".join(problems[:5]))
        return 1
    print(f"{len(rows)} rows agree")
    return 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))
