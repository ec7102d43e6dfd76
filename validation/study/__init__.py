"""Parameter studies of TriWheel.fmu on Dask (issue 5).

Run from validation/ (the package is `study`, importable from there)::

    cd validation
    python -m study run studies/k_c1_grid.toml [--out DIR] [--workers N] [--scheduler ADDRESS]
    python -m study plot DIR --heatmap METRIC X Y --png FILE
    python -m study plot DIR --line METRIC X [--png FILE]

or from Python (a notebook with validation/ on sys.path)::

    from study import run_study
    df = run_study("studies/k_c1_grid.toml", out="results/studies/k_c1")

`--scheduler` workers need only numpy, fmpy and distributed: the driver ships this package
and the FMU to them (ship.py). See spec.py for the TOML format, metrics.py for the metric
definitions and the fall criterion, store.py for the results layout, lean.py for the
simulation loop, runner.py for chunking, retries and timeouts.

The public names are imported lazily so that a Dask worker importing `study.worker` does
not pay for (or need) pandas, pyarrow and tqdm.
"""

import sys as _sys

__all__ = ["run_study", "Study", "load_spec", "load_results"]


def _drop_stale_submodules():
    # When a worker re-imports this package from a newer shipped zip (ship.py), submodules
    # loaded from the older copy would stay in sys.modules and be used; drop them so the
    # next import comes from the same place as this __init__.
    here = list(globals().get("__path__", []))
    for name, mod in list(_sys.modules.items()):
        if name.startswith(__name__ + ".") and mod is not None:
            f = getattr(mod, "__file__", None) or ""
            if here and not any(f.startswith(p) for p in here):
                del _sys.modules[name]
                # `from . import x` returns the package attribute when there is one
                if globals().get(name[len(__name__) + 1:]) is mod:
                    del globals()[name[len(__name__) + 1:]]


_drop_stale_submodules()


def __getattr__(name):
    if name == "run_study":
        from .runner import run_study
        return run_study
    if name == "Study":
        from .spec import Study
        return Study
    if name == "load_spec":
        from .spec import load
        return load
    if name == "load_results":
        from .store import load
        return load
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
