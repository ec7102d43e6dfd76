"""Custom metrics for study files (`custom_metrics = ["my_metrics.py:forward_progress"]`).

A metric is a function of one run's time series: `res["time"]` and `res[NAME]` for the FMU
outputs named in `outputs` (and those the built-in metrics record), `res.params` the point's
start values. It returns one number; `unit` goes to plots, the report and the Parquet schema.
"""

from triwheel_study import metric


@metric("body.x.progress", unit="m", outputs=["body.x"])
def forward_progress(res):
    """How far the platform moved along the world x axis over the run (m, signed)."""
    x = res["body.x"]
    return x[-1] - x[0]
