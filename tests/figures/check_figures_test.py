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
print("\n".join(failures) or "check_figures: 5 cases as expected")
sys.exit(1 if failures else 0)
