"""What a Dask cluster adds to each case of a sweep, against `takt sweep` on this machine.

    PYTHONPATH=build/python /usr/bin/python3 bench/sweep_overhead.py [CASES] [WORKERS]

Runs one sweep of CASES (default 200) `evaluate` cases over examples/move.toml three ways, each into a
fresh folder: `takt sweep --workers W`, takt.sweep on this machine, and takt.sweep on a started
LocalCluster of W workers (its start-up not counted). Prints each wall time and the cluster's overhead
per case, (cluster − local) · W / CASES: the time a worker spends on a case beyond running it.
"""
import io
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import takt
from distributed import Client, LocalCluster

HERE = Path(__file__).resolve().parent.parent


def sweep_file(folder, cases):
    shutil.copy(HERE / "examples" / "move.toml", folder / "move.toml")
    (folder / "sweep.toml").write_text(f"""kind = "sweep"
base = "move.toml"
command = "evaluate"
[sampling]
kind = "latin-hypercube"
count = {cases}
seed = 1
[[vary]]
key = "axis.r.limits.velocity"
range = [400.0, 1200.0]
[[vary]]
key = "wafer.friction_coefficient"
range = [0.1, 0.3]
""")
    return folder / "sweep.toml"


def main():
    cases = int(sys.argv[1]) if len(sys.argv) > 1 else 200
    workers = int(sys.argv[2]) if len(sys.argv) > 2 else 2
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        spec = sweep_file(folder, cases)
        start = time.monotonic()
        subprocess.run([takt.sweep.executable(), "sweep", spec, "--out", folder / "command", "--workers",
                        str(workers)], check=True, capture_output=True)
        local = time.monotonic() - start
        start = time.monotonic()
        takt.sweep(str(spec), out=str(folder / "module"), workers=workers, progress=io.StringIO())
        module = time.monotonic() - start
        with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
                Client(cluster) as client:
            start = time.monotonic()
            takt.sweep(str(spec), client=client, out=str(folder / "dask"), progress=io.StringIO())
            dask = time.monotonic() - start
        same = (folder / "command" / "results.csv").read_bytes() == (folder / "dask" / "results.csv").read_bytes()
    print(f"{cases} evaluate cases, {workers} workers: takt sweep {local:.2f} s, takt.sweep here {module:.2f} s, "
          f"LocalCluster {dask:.2f} s; cluster overhead {(dask - local) * workers / cases * 1000:.1f} ms a case; "
          f"results.csv {'identical' if same else 'DIFFERENT'}")


if __name__ == "__main__":
    main()
