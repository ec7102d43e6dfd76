"""Parameter studies of TriWheel.fmu on Dask (issues 5, 14 and 35), import name `triwheel_study`.

Installed into the project's venv by `bash validation/setup.sh` (an editable install of
validation/pyproject.toml, distribution `triwheel-study`), so it imports from any
directory::

    python -m triwheel_study run validation/studies/k_c1_grid.toml [--out DIR] [--workers N] [--dry-run]
    python -m triwheel_study plot DIR --heatmap METRIC X Y [--png FILE]
    python -m triwheel_study sensitivity DIR --metric METRIC
    python -m triwheel_study report DIR
    python -m triwheel_study sizing DIR          # the drives' figures per joint (sizing.py)
    python -m triwheel_study export DIR [--csv FILE]
    python -m triwheel_study columns SPEC_OR_DIR  # every column with its unit

or from Python (a LocalCluster spawns worker processes that import the main module again,
so a script needs the guard)::

    from triwheel_study import run_study

    if __name__ == "__main__":
        df = run_study("validation/studies/k_c1_grid.toml", out="results/studies/k_c1", workers=2)

`--scheduler` workers need only numpy, fmpy and distributed: the driver ships this package
and the FMU to them (ship.py). See spec.py for the TOML format and the checks, metrics.py
for the metrics, verdicts and custom metrics, store.py for the results layout and its
metadata, sensitivity.py for Sobol'/Morris, report.py for the report, sizing.py for the
drives' figures, lean.py for the simulation loop, runner.py for chunking, retries, timeouts
and Ctrl-C. The old import name `study` is an alias for one release (study/__init__.py).

The public names are imported lazily so that a Dask worker importing `triwheel_study.worker` does
not pay for (or need) pandas, pyarrow and tqdm.
"""

import sys as _sys

__all__ = ["run_study", "Study", "SpecError", "load_spec", "load_results", "metric", "analyze", "write_report"]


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
                if globals().get(name[len(__name__) + 1 :]) is mod:
                    del globals()[name[len(__name__) + 1 :]]


_drop_stale_submodules()


# public name -> (submodule, attribute), imported on first use
_LAZY = {
    "run_study": ("runner", "run_study"),
    "Study": ("spec", "Study"),
    "SpecError": ("spec", "SpecError"),
    "load_spec": ("spec", "load"),
    "load_results": ("store", "load"),
    "metric": ("metrics", "metric"),
    "analyze": ("sensitivity", "analyze"),
    "write_report": ("report", "write"),
}


def __getattr__(name):
    if name in _LAZY:
        import importlib

        mod, attr = _LAZY[name]
        return getattr(importlib.import_module(f"{__name__}.{mod}"), attr)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
