"""takt: motion profiles for wafer-transfer robots (design, exact metrics, simulation, ILC, sweeps).

The compiled extension (takt._takt) holds the library's calls; this package adds the pure-Python
modules over it: takt.sweep, a module that is also called as a function (docs/python.md).
"""
from ._takt import *  # noqa: F401,F403 - the extension's names are the package's
from ._takt import __doc__ as __doc__  # noqa: F401


def __getattr__(name):
    # takt.sweep is imported when first used, so that `python3 -m takt.sweep` runs it afresh.
    if name == "sweep":
        import importlib

        return importlib.import_module(".sweep", __name__)
    raise AttributeError(f"module 'takt' has no attribute {name!r}")
