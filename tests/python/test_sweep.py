"""takt.sweep against `takt sweep` on the same sweep file: the same results.csv and case.toml bytes,
run on this machine, as a dict spec, and on a Dask LocalCluster of two workers."""
import csv
import filecmp
import io
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import takt

TAKT = str(Path(os.environ["TAKT"]).resolve())
EXAMPLES = Path(os.environ["EXAMPLES"]).resolve()
SWEEP = """kind = "sweep"
base = "move.toml"
command = "evaluate"
[[vary]]
key = "axis.theta.limits.velocity"
values = [2.0, 3.0, 4.0]
[[vary]]
key = "target.r"
range = [300.0, 400.0]
count = 4
"""
CASES = 12


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """The sweep file beside its base, and the command's own run of it."""
    folder = tmp_path_factory.mktemp("sweep")
    shutil.copy(EXAMPLES / "move.toml", folder / "move.toml")
    (folder / "sweep.toml").write_text(SWEEP)
    subprocess.run([TAKT, "sweep", folder / "sweep.toml", "--out", folder / "command"], check=True,
                   capture_output=True)
    return folder


def same_cases(a, b):
    assert (a / "results.csv").read_bytes() == (b / "results.csv").read_bytes()
    for n in range(CASES):
        case = f"cases/{n:04d}/case.toml"
        assert filecmp.cmp(a / case, b / case, shallow=False), case


def test_the_module_gives_the_commands_table_and_keeps_arrays(reference, tmp_path):
    out = tmp_path / "module"
    rows = takt.sweep(str(reference / "sweep.toml"), out=str(out), workers=2, progress=io.StringIO())
    same_cases(reference / "command", out)
    assert len(rows) == CASES and all(r["status"] == "ok" for r in rows)
    with open(out / "results.csv", newline="") as f:
        table = list(csv.DictReader(f))
    for row, record in zip(table, rows):
        assert row["case"] == record["case"]
        assert float(row["travel_time"]) == record["travel_time"]
        assert float(row["axes.theta.peak_velocity"]) == record["axes"]["theta"]["peak_velocity"]
        assert float(row["target.r"]) == record["target.r"]
    # Run again: every case is complete, nothing runs, the same rows come back.
    assert takt.sweep(str(reference / "sweep.toml"), out=str(out), progress=io.StringIO()) == rows


def test_a_dict_spec_reads_its_paths_from_the_working_folder(reference, tmp_path, monkeypatch):
    import tomllib

    monkeypatch.chdir(reference)
    spec = tomllib.loads(SWEEP)
    rows = takt.sweep(spec, out=str(tmp_path / "dict"), progress=io.StringIO())
    assert len(rows) == CASES
    same_cases(reference / "command", tmp_path / "dict")
    spec["vary"][0]["key"] = "axis.theta.limits.speed"
    with pytest.raises(takt.InputError, match=r"vary\[0\].key: axis.theta.limits.speed"):
        takt.sweep(spec, out=str(tmp_path / "bad"), progress=io.StringIO())
    assert not (tmp_path / "bad").exists()


def test_a_dask_local_cluster_gives_the_same_bytes(reference, tmp_path):
    try:
        import distributed  # noqa: F401
    except ImportError as e:
        print(f"skipped: python3-distributed cannot be imported ({e})", file=sys.stderr)
        pytest.skip(f"python3-distributed cannot be imported: {e}")
    out = tmp_path / "dask"
    run = subprocess.run([sys.executable, "-m", "takt.sweep", reference / "sweep.toml", "--out", out,
                          "--workers", "2"], capture_output=True, text=True, env=dict(os.environ, TAKT_EXECUTABLE=TAKT))
    assert run.returncode == 0, run.stderr
    assert "RuntimeWarning" not in run.stderr, run.stderr
    same_cases(reference / "command", out)
