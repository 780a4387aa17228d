"""Checks the motor columns of a sampled move against the cell's linkage from the rows alone
(docs/cell-spec.md, "Kinematics"): the forward kinematics written out here maps motor1, motor2 back to
r and theta, and the motors' angle, velocity and acceleration columns are each other's derivatives
(central differences between neighbouring rows). With --limits, the angles' own differences (the
rate and its rate) also stay within the file's [robot.motor.N.limits].
Usage: check_motor_columns.py CELL.toml TRAJECTORY.csv [--limits]
"""
import csv
import math
import sys
import tomllib

POSITION_TOL = 1e-9  # [mm], [rad]
DERIVATIVE_SHARE = 1e-3  # of the column's largest magnitude
LIMIT_SHARE = {"velocity": 1e-6, "acceleration": 1e-3}  # over a limit that differences may show


def forward(k, m1, m2):
    if k["kind"] == "scara":
        beta, theta = m2 / 2, m1 + m2 / 2
    else:
        beta, theta = (m1 - m2) / 2, (m1 + m2) / 2
    l1, l2, c, e = k["upper_arm"], k["forearm"], k["hand"], k.get("pin_offset", 0.0)
    return c + l1 * math.cos(beta) + math.sqrt(l2**2 - (l1 * math.sin(beta) - e) ** 2), theta


def limit_problems(rows, limits):
    problems = []
    for n, motor in ((1, "motor1"), (2, "motor2")):
        lim = limits[str(n)]["limits"]
        for before, at, after in zip(rows, rows[1:], rows[2:-1]):  # the last row is off the grid
            h = after["t"] - at["t"]
            velocity = abs(after[motor] - before[motor]) / (after["t"] - before["t"])
            acceleration = abs(after[motor] - 2 * at[motor] + before[motor]) / h**2
            for name, value in (("velocity", velocity), ("acceleration", acceleration)):
                if value > lim[name] * (1 + LIMIT_SHARE[name]):
                    problems.append(f"t = {at['t']}: {motor} {name} {value} over its limit {lim[name]}")
                    break
    return problems


def main(cell_path, csv_path, *options):
    with open(cell_path, "rb") as f:
        robot = tomllib.load(f)["robot"]
    k = robot["kinematics"]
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
    if "--limits" in options:
        problems += limit_problems(rows, robot["motor"])
    if problems:
        print("\n".join(problems[:5]))
        return 1
    print(f"{len(rows)} rows agree")
    return 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))
