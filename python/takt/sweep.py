"""Layout and recipe sweeps (docs/sweep-spec.md), on this machine or a Dask cluster.

    /usr/bin/python3 -m takt.sweep SWEEP.toml --out DIR [--scheduler tcp://HOST:8786] [--workers N]

lays out the cases as `takt sweep` does, runs each one on a Dask worker (each worker runs the takt
command as a child process, so every worker needs this package importable and the takt command:
the package's bin/takt, or TAKT_EXECUTABLE, or takt on its PATH), and writes the same results.csv and
case.toml bytes as `takt sweep`. Without --scheduler it starts a LocalCluster of N workers.
"""
import argparse
import os
import shutil
import sys
import time
import types

from . import _takt

DEFAULT_LOCAL_WORKERS = 2  # a LocalCluster's workers when none are asked for

# A Dask nanny gives its workers MALLOC_TRIM_THRESHOLD_ for their own heaps; a case's takt command,
# which inherits it, runs its searches a fifth slower under it. Cases run with the allocator's default,
# as `takt sweep` runs them (read once at a process's start: the worker's own heap keeps its setting).
os.environ.pop("MALLOC_TRIM_THRESHOLD_", None)


def executable():
    """The takt command this package runs cases with: TAKT_EXECUTABLE, its own bin/takt, or PATH's."""
    named = os.environ.get("TAKT_EXECUTABLE")
    if named:
        return named
    bundled = os.path.join(os.path.dirname(os.path.abspath(__file__)), "bin", "takt")
    if os.access(bundled, os.X_OK):
        return bundled
    found = shutil.which("takt")
    if found:
        return found
    raise RuntimeError("the takt command is not found: set TAKT_EXECUTABLE or put takt on PATH")


def run_case(run):
    """Runs one case of a plan (what each worker calls): (ok, message). The worker's own takt runs it."""
    return _takt._run_case(dict(run, executable=executable()))


def _gnuplot_runs():
    return shutil.which("gnuplot") is not None


PROGRESS_STEPS = 10  # lines of progress when the stream is not a terminal


def _show(done, total, failed, start, stream):
    elapsed = time.monotonic() - start
    rate = done / elapsed if elapsed > 0 else 0.0
    left = (total - done) / rate if rate > 0 else float("nan")
    line = f"sweep: {done}/{total} cases ({failed} failed), {rate:.2f} cases/s, {left:.0f} s left"
    if stream.isatty():
        stream.write("\r" + line + "\033[K" + ("\n" if done == total else ""))
    elif done == total or done * PROGRESS_STEPS // total != (done - 1) * PROGRESS_STEPS // total:
        stream.write(line + "\n")
    stream.flush()


def sweep(spec_or_path, client=None, out=None, workers=None, progress=None):
    """Runs a sweep and returns its results: a dict per case with results.csv's columns, a summary's
    arrays kept as lists. `spec_or_path` is a sweep file or a dict holding what one would (relative
    paths from the working folder); `out` its folder (default: SWEEP's name without .toml, beside it,
    or ./sweep for a dict). With a Dask `client` the cases run on its workers; without, on this
    machine, `workers` at a time (default: its cores). A sweep run again skips its complete cases."""
    if out is None:
        out = os.path.splitext(str(spec_or_path))[0] if not isinstance(spec_or_path, dict) else "sweep"
    out = os.path.abspath(out)
    start = time.monotonic()
    plan = _takt._sweep_plan(spec_or_path, out, executable())
    pending = [run for run in plan if not run["complete"]]
    stream = progress if progress is not None else sys.stderr
    total, done, failed = len(plan), len(plan) - len(pending), 0
    if client is None:
        from concurrent.futures import ThreadPoolExecutor, as_completed

        with ThreadPoolExecutor(max_workers=workers or os.cpu_count() or 1) as pool:
            futures = [pool.submit(run_case, run) for run in pending]
            for f in as_completed(futures):
                done, failed = done + 1, failed + (0 if f.result()[0] else 1)
                _show(done, total, failed, start, stream)
    else:
        from distributed import as_completed

        futures = client.map(run_case, pending, pure=False)
        for f in as_completed(futures):
            done, failed = done + 1, failed + (0 if f.result()[0] else 1)
            _show(done, total, failed, start, stream)
    return _takt._sweep_finish(spec_or_path, out, time.monotonic() - start, _gnuplot_runs())


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python3 -m takt.sweep", description=__doc__.split("\n\n")[0])
    parser.add_argument("sweep", help="sweep file (TOML, kind = \"sweep\")")
    parser.add_argument("--out", required=True, help="output folder")
    parser.add_argument("--scheduler", help="a Dask scheduler's address (tcp://HOST:8786); default: a LocalCluster")
    parser.add_argument("--workers", type=int, default=DEFAULT_LOCAL_WORKERS, help="the LocalCluster's workers")
    args = parser.parse_args(argv)
    try:
        from distributed import Client, LocalCluster
    except ImportError as e:
        print(f"error: Dask's distributed is not importable ({e}): apt-get install python3-distributed", file=sys.stderr)
        return 2
    try:
        if args.scheduler:
            with Client(args.scheduler) as client:
                rows = sweep(args.sweep, client=client, out=args.out)
        else:
            with LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True,
                              dashboard_address=None) as cluster, Client(cluster) as client:
                rows = sweep(args.sweep, client=client, out=args.out)
    except _takt.InputError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    failed = sum(1 for r in rows if r["status"] != "ok")
    print(f"sweep: {len(rows) - failed} cases ok, {failed} failed; wrote {args.out}/results.csv", file=sys.stderr)
    return 0


class _CallableModule(types.ModuleType):
    """takt.sweep(...) is takt.sweep.sweep(...)."""

    def __call__(self, *args, **kwargs):
        return sweep(*args, **kwargs)


if __name__ == "__main__":
    # Run as the module takt.sweep, not as __main__: the workers then find run_case by its name.
    from takt.sweep import main as module_main

    sys.exit(module_main())
else:
    sys.modules[__name__].__class__ = _CallableModule
