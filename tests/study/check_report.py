"""Checks a `takt study` report folder: every link resolves inside it, nothing is fetched over the
network, the headline numbers of summary.json agree with the tables, and the tables agree with
figures derived independently of takt (closed forms, the paper's parameters)."""
import csv
import json
import math
import re
import sys
from html.parser import HTMLParser
from pathlib import Path

folder = Path(sys.argv[1])
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


class Links(HTMLParser):
    def __init__(self):
        super().__init__()
        self.links = []

    def handle_starttag(self, tag, attrs):
        for name, value in attrs:
            if name in ("href", "src") and value is not None:
                self.links.append(value)


html = (folder / "index.html").read_text(encoding="utf-8")
parser = Links()
parser.feed(html)
check(len(parser.links) > 20, f"index.html has only {len(parser.links)} links")
for link in parser.links:
    if link.startswith("#"):
        check(f'id="{link[1:]}"' in html, f"anchor {link} has no target")
        continue
    check(not re.match(r"^[a-z]+:", link), f"index.html links outside its folder: {link}")
    check((folder / link).is_file(), f"index.html links {link}, which is missing")
# The page's column headers are words (with units), not the CSV's machine names.
headers = re.findall(r"<th>([^<]*)</th>", html)
check(len(headers) > 100, f"index.html has only {len(headers)} column headers")
machine = sorted({h for h in headers if "_" in h})
check(not machine, f"column headers still machine names: {machine[:5]}")
check("travel time [s]" in headers and "peak acceleration [mm/s²]" in headers,
      "the tables lack the worded headers with units")
for extra in ("study.toml", "summary.json"):
    check((folder / extra).is_file(), f"{extra} is missing")


def table(name):
    with open(folder / "tables" / f"{name}.csv", newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))


def number(text):
    return float(text) if text != "" else None


summary = json.loads((folder / "summary.json").read_text())
for move in summary["moves"]:
    rows = table(f"simulation-{move['name']}")
    check(len(rows) == len(move["candidates"]), f"{move['name']}: table and summary list different profiles")
    eligible = [r for r in rows if r["verdict"] in ("eligible", "recommended")]
    recommended = move["recommended"]
    if recommended is None:
        check(not eligible, f"{move['name']}: eligible profiles but no recommendation")
        continue
    row = [r for r in rows if r["profile"] == recommended["profile"]]
    check(len(row) == 1 and row[0]["verdict"] == "recommended",
          f"{move['name']}: the recommended {recommended['profile']} is not the table's")
    row = row[0]
    for key in ("travel_time", "move_and_settle", "settling_time"):
        check(math.isclose(number(row[key]), recommended[key], rel_tol=1e-12, abs_tol=1e-15),
              f"{move['name']}: {key} {row[key]} in the table, {recommended[key]} in summary.json")
    best = min(number(r["move_and_settle"]) for r in eligible)
    check(recommended["move_and_settle"] <= best, f"{move['name']}: a shorter eligible move-and-settle exists")
    check(recommended["slip_margin"] >= move["required_safety_factor"] * (1 - 1e-6),
          f"{move['name']}: recommended slip margin {recommended['slip_margin']} below the safety factor")
    check(recommended["profile"] in html.split('id="summary"')[1].split("</div>")[0],
          f"{move['name']}: the page's summary does not name {recommended['profile']}")
    # Every settled profile: move-and-settle is travel + settling.
    for r in rows:
        if r["settling_time"]:
            check(math.isclose(number(r["move_and_settle"]), number(r["travel_time"]) + number(r["settling_time"]),
                               rel_tol=1e-12), f"{move['name']} {r['profile']}: move_and_settle != T + settling")

# Independent figures: symmetric Bezier profiles take T = x1 + S/x2 (accel and decel ramps each cover
# x1·x2/2); the paper's quintic peaks at 1926.36 mm/s² (docs/method.md §1: not at u = 1/2); Eq 6 is μs·g/SF.
distances = {"linear": 680.0, "rotation": math.pi / 2}
for move, distance in distances.items():
    path = folder / "tables" / f"design-{move}.csv"
    if not path.exists():
        continue
    for r in table(f"design-{move}"):
        expected = number(r["accel_time"]) + distance / number(r["velocity"])
        check(math.isclose(number(r["travel_time"]), expected, rel_tol=1e-12),
              f"design-{move} {r['profile']}: T {r['travel_time']} != x1 + S/x2 = {expected}")
    for r in table(f"profiles-{move}"):
        # The paper's rotation prints x2 = 1.0472 rad/s for π/3: its own profiles may pass v_max by the print.
        slack = 5e-5 if "paper" in r["profile"] else 1e-9
        check(number(r["peak_velocity"]) <= {"linear": 800.0, "rotation": math.pi / 3}[move] * (1 + slack),
              f"profiles-{move} {r['profile']}: over v_max")
exact = {r["profile"]: r for r in table("paper-exact-linear")}
check(abs(number(exact["paper quintic"]["peak_acceleration"]) - 1926.36) < 0.01,
      f"paper quintic peak acceleration {exact['paper quintic']['peak_acceleration']}, expected 1926.36")
check(number(exact["paper quintic"]["excess_percent"]) > 12.0, "the paper's quintic should exceed its limit")
slip = {r["quantity"]: r for r in table("slip-thresholds")}
check(math.isclose(number(slip["μs·g/SF (Eq 6)"]["takt"]), 0.21 * 9806.65 / 1.2, rel_tol=1e-12), "Eq 6 limit")
table2 = table("rsm-table2")
check(abs(number(table2[0]["r2"]) - 94.80) < 0.01 and abs(number(table2[1]["pred_r2"]) - 71.55) < 0.01,
      "Table 2 not reproduced")

# The route on the frog-leg: each design keeps its motors and is never slower than the scaled polar
# reference, nor its travel faster than its curve allows; the robot cycle is the legs' sum, and the
# cell's own cycle asks that arm's motors for more than they give.
if (folder / "tables" / "linkage-transfers.csv").exists():
    legs = table("linkage-transfers")
    for r in legs:
        name = f"linkage-transfers {r['leg']}"
        check(number(r["motor_limit_ratio"]) <= 1 + 1e-6, f"{name}: motor-limit ratio {r['motor_limit_ratio']}")
        check(number(r["scaled_polar_factor"]) >= 1, f"{name}: slow-down below 1")
        check(number(r["transfer_time"]) <= number(r["scaled_polar_time"]), f"{name}: slower than scaled polar")
        saving = (1 - number(r["transfer_time"]) / number(r["scaled_polar_time"])) * 100
        check(math.isclose(number(r["arm_saving_percent"]), saving, rel_tol=1e-9, abs_tol=1e-9),
              f"{name}: arm saving {r['arm_saving_percent']} != {saving}")
        check(number(r["travel_over_path_bound"]) >= 1 - 1e-3, f"{name}: travel under its path's bound")
    cycle = {r["figure"]: r for r in table("linkage-cycle")}
    robot = number(cycle["robot cycle time [s]"]["linkage"])
    check(math.isclose(robot, sum(number(r["transfer_time"]) for r in legs), rel_tol=1e-12),
          f"linkage-cycle: robot cycle {robot} is not the legs' sum")
    linkage = summary["cell"]["linkage"]
    check(math.isclose(linkage["robot_cycle_time"], robot, rel_tol=1e-15), "summary.json: linkage robot cycle")
    ratio = number(cycle["the cell's cycle on this arm: motor-limit ratio"]["linkage"])
    check(ratio is not None and ratio > 1, f"linkage-cycle: the cell's cycle within the arm's motors ({ratio})")

# The cluster tool: each lot's wafers per hour is 3600 · wafers / makespan, the shorter lot's sequence
# is the one named, the table agrees with summary.json, and every swap is no slower than its
# sequential swap and keeps both wafers' margins at the safety factor.
if (folder / "tables" / "cluster.csv").exists():
    cluster = summary["cell"]["cluster"]
    rows = {r["figure"]: r for r in table("cluster")}
    makespans = {}
    for name, s in cluster["sequences"].items():
        if "unavailable" in s:
            continue
        makespans[name] = s["makespan"]
        check(math.isclose(s["lot_wafers_per_hour"], 3600 * cluster["wafers"] / s["makespan"], rel_tol=1e-12),
              f"cluster {name}: lot wafers per hour")
        check(math.isclose(s["wafers_per_hour"], 3600 / s["cycle_time"], rel_tol=1e-12), f"cluster {name}: wafers per hour")
        check(number(rows["lot: makespan [s]"][name]) == s["makespan"], f"cluster {name}: table makespan")
        check(s["first_wafer_out"] < s["makespan"], f"cluster {name}: the first wafer back after the lot")
    check(cluster["faster"] == min(makespans, key=makespans.get), f"cluster: faster {cluster['faster']} of {makespans}")
    if (folder / "tables" / "cluster-swaps.csv").exists():
        for r in table("cluster-swaps"):
            name = f"cluster-swaps {r['station']} ({r['picking_blade']})"
            check(number(r["swap_time"]) <= number(r["sequential_time"]) + 1e-12, f"{name}: slower than sequential")
            check(min(number(r["min_slip_margin_A"]), number(r["min_slip_margin_B"])) >= 1.2 - 1e-9, f"{name}: slip margin")

if failures:
    print("\n".join(failures))
    sys.exit(1)
print(f"report {folder}: {len(parser.links)} links resolve; summary agrees with the tables")
