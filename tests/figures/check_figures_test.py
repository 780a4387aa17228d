"""check_figures.py fails a figure worse than recorded beyond its tolerance, reports one better, and
fails a figure it cannot find."""
import json
import subprocess
import sys
import tempfile
from pathlib import Path

checker = Path(__file__).with_name("check_figures.py")
figures = """
[[figure]]
name = "time"
run = "r"
path = "moves[name=a].recommended.move_and_settle"
value = 2.0
tolerance = 0.01
better = "lower"
[[figure]]
name = "rate"
run = "r"
path = "cell.wafers_per_hour"
value = 200.0
tolerance = 0.01
better = "higher"
"""


def entry(name, run, path, value, better):
    """One [[figure]] of a figures file, held to 1 %."""
    return (f'[[figure]]\nname = "{name}"\nrun = "{run}"\npath = "{path}"\nvalue = {value}\n'
            f'tolerance = 0.01\nbetter = "{better}"\n')


def check(figures_toml, files):
    """check_figures.py on FIGURES_TOML with each run NAME=FILE written from files {FILE: text}."""
    with tempfile.TemporaryDirectory() as work:
        Path(work, "f.toml").write_text(figures_toml)
        pairs = []
        for name, text in files.items():
            Path(work, name).write_text(text)
            pairs.append(f"{Path(name).stem}={Path(work, name)}")
        done = subprocess.run([sys.executable, checker, Path(work, "f.toml"), *pairs], capture_output=True, text=True)
        return done.returncode, done.stdout


def run(time, rate, cell=True):
    summary = {"moves": [{"name": "a", "recommended": {"move_and_settle": time}}]}
    if cell:
        summary["cell"] = {"wafers_per_hour": rate}
    return check(figures, {"r.json": json.dumps(summary)})


failures = []
code, out = run(2.0, 200.0)
failures += [] if code == 0 and "0 worse" in out else [f"equal figures: exit {code}\n{out}"]
code, out = run(2.03, 200.0)
failures += [] if code == 1 and "WORSE" in out else [f"a 1.5 % longer time passed: exit {code}\n{out}"]
code, out = run(2.0, 197.0)
failures += [] if code == 1 and "WORSE" in out else [f"a 1.5 % lower rate passed: exit {code}\n{out}"]
code, out = run(1.9, 210.0)
failures += [] if code == 0 and out.count("better: update the file") == 2 else [f"improvements: exit {code}\n{out}"]
code, out = run(2.0, 200.0, cell=False)
failures += [] if code == 1 and "MISSING" in out else [f"a missing figure passed: exit {code}\n{out}"]


def run_paths(batch):
    """A run whose JSON is a list (picked by a field at the root) and a figure picked by its index."""
    listed = entry("hypervolume", "b", "[name=b].hypervolume", 10.0, "higher") + entry(
        "second leg", "c", "legs[1].transfer_time", 3.0, "lower")
    legs = {"legs": [{"transfer_time": 9.0}, {"transfer_time": 3.0}]}
    return check(listed, {"b.json": json.dumps(batch), "c.json": json.dumps(legs)})


def run_csv(rows):
    """A CSV run: its rows, the last picked from the end."""
    listed = entry("least jerk", "f", "[-1].peak_jerk", 100.0, "lower")
    return check(listed, {"f.csv": "travel_time,peak_jerk\n" + "".join(f"{t},{j}\n" for t, j in rows)})


code, out = run_csv([(1.0, 900.0), (2.0, 100.0)])
failures += [] if code == 0 and "ok  least jerk" in out else [f"a CSV's last row: exit {code}\n{out}"]
code, out = run_csv([(1.0, 100.0), (2.0, 120.0)])
failures += [] if code == 1 and "WORSE  least jerk" in out else [f"a CSV's last row, worse: exit {code}\n{out}"]
code, out = run_paths([{"name": "a", "hypervolume": 1.0}, {"name": "b", "hypervolume": 10.0}])
failures += [] if code == 0 and out.count(" ok  ") == 2 else [f"list root and index: exit {code}\n{out}"]
code, out = run_paths([{"name": "a", "hypervolume": 10.0}, {"name": "b", "hypervolume": 9.0}])
failures += [] if code == 1 and "WORSE  hypervolume" in out else [f"the entry picked at the root: exit {code}\n{out}"]
print("\n".join(failures) or "check_figures: 9 cases as expected")
sys.exit(1 if failures else 0)
