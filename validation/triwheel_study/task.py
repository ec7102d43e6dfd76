"""The function a study's Dask tasks name: a dependency-free shim around worker.run_chunk.

Recent distributed versions unpickle the task graph on the scheduler, which therefore has
to import the module a task's function lives in. This module imports nothing at import
time, so a scheduler needs the shipped package (ship.py) but not fmpy or numpy.
"""


def run_chunk(chunk):
    from .worker import run_chunk as run

    return run(chunk)
