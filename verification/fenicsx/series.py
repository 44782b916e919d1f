"""series.py: a run's series.csv (reference_fe's or the FEniCSx host's: the same columns) as
rows, for the FEniCSx checks and studies.  Reading is examples/reference_fe/fe_io.py's."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__)))), "examples", "reference_fe"))
import fe_io  # noqa: E402


def series(d):
    """the rows of d/series.csv (lists of floats, columns in the file's order)"""
    cols = fe_io.read_series(os.path.join(d, "series.csv"))
    return [list(r) for r in zip(*cols.values())]


def at(rows, t, col):
    """column col of the row at time t (s), NaN if no row is there"""
    for r in rows:
        if abs(r[0] - t) < 1e-9 * max(1, t):
            return r[col]
    return float("nan")
