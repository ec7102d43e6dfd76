"""Parameter studies of TriWheel.fmu on Dask (issue 5).

Run from validation/ (the package is `study`, importable from there)::

    cd validation
    python -m study run studies/k_c1_grid.toml [--out DIR] [--workers N] [--scheduler ADDRESS]
    python -m study plot DIR --heatmap METRIC X Y --png FILE
    python -m study plot DIR --line METRIC X [--png FILE]

or from Python (a notebook with validation/ on sys.path)::

    from study import run_study
    df = run_study("studies/k_c1_grid.toml", out="results/studies/k_c1")

`--scheduler` workers must be able to import `study` (start them with validation/ on
PYTHONPATH) and read the FMU path. See spec.py for the TOML format, metrics.py for the
metric definitions and the fall criterion, store.py for the results layout.
"""

from .runner import run_study
from .spec import Study, load as load_spec
from .store import load as load_results

__all__ = ["run_study", "Study", "load_spec", "load_results"]
