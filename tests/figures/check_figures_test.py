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


def run(time, rate, cell=True):
    with tempfile.TemporaryDirectory() as work:
        Path(work, "f.toml").write_text(figures)
        summary = {"moves": [{"name": "a", "recommended": {"move_and_settle": time}}]}
        if cell:
            summary["cell"] = {"wafers_per_hour": rate}
        Path(work, "s.json").write_text(json.dumps(summary))
        done = subprocess.run([sys.executable, checker, Path(work, "f.toml"), f"r={Path(work, 's.json')}"],
                              capture_output=True, text=True)
        return done.returncode, done.stdout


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
    listed = """
[[figure]]
name = "hypervolume"
run = "b"
path = "[name=b].hypervolume"
value = 10.0
tolerance = 0.01
better = "higher"
[[figure]]
name = "second leg"
run = "c"
path = "legs[1].transfer_time"
value = 3.0
tolerance = 0.01
better = "lower"
"""
    with tempfile.TemporaryDirectory() as work:
        Path(work, "f.toml").write_text(listed)
        Path(work, "b.json").write_text(json.dumps(batch))
        Path(work, "c.json").write_text(json.dumps({"legs": [{"transfer_time": 9.0}, {"transfer_time": 3.0}]}))
        done = subprocess.run([sys.executable, checker, Path(work, "f.toml"), f"b={Path(work, 'b.json')}",
                               f"c={Path(work, 'c.json')}"], capture_output=True, text=True)
        return done.returncode, done.stdout




def run_csv(rows):
    """A CSV run: its rows, the last picked from the end."""
    listed = """
[[figure]]
name = "least jerk"
run = "f"
path = "[-1].peak_jerk"
value = 100.0
tolerance = 0.01
better = "lower"
"""
    with tempfile.TemporaryDirectory() as work:
        Path(work, "f.toml").write_text(listed)
        Path(work, "f.csv").write_text("travel_time,peak_jerk\n" + "".join(f"{t},{j}\n" for t, j in rows))
        done = subprocess.run([sys.executable, checker, Path(work, "f.toml"), f"f={Path(work, 'f.csv')}"],
                              capture_output=True, text=True)
        return done.returncode, done.stdout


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
