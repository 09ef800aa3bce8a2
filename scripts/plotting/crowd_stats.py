"""Per-crowd-size statistics of plot_crowds.py: median, interquartile range and mean of a
column, for the curves of the figure and the limits of its axes."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

from .crowd_data import CrowdStudy
from .tables import finite_values


@dataclass
class Curve:
    """Per crowd size: median, quartiles and mean (NaN where there is no value)."""

    sizes: np.ndarray
    median: np.ndarray
    low: np.ndarray
    high: np.ndarray
    mean: np.ndarray


def summarise(table: pd.DataFrame, column: str, sizes: list[int]) -> Curve:
    """Median, interquartile range and mean of a column's finite values at every crowd size."""
    stats = np.full((4, len(sizes)), np.nan)
    for i, size in enumerate(sizes):
        values = finite_values(table.loc[table["crowd_size"] == size, column])
        if values.size:
            stats[0, i] = np.median(values)
            stats[1, i], stats[2, i] = np.percentile(values, [25, 75])
            stats[3, i] = values.mean()
    return Curve(np.asarray(sizes, dtype=float), *stats)


def solved_runs(study: CrowdStudy, weight: float) -> pd.DataFrame:
    """The solved occlusion-planned rows of one weight."""
    runs = study.runs
    return runs[(runs["weight"] == weight) & runs["solved"]]


def _finite(arrays) -> np.ndarray:
    """The finite values of all the arrays, flattened into one."""
    return finite_values(np.concatenate([np.asarray(a, dtype=float).ravel() for a in arrays]))


def finite_max(*arrays) -> float:
    """The largest finite value of the arrays; NaN when there is none."""
    values = _finite(arrays)
    return float(values.max()) if values.size else math.nan


def finite_min(*arrays) -> float:
    """The smallest finite value of the arrays; NaN when there is none."""
    values = _finite(arrays)
    return float(values.min()) if values.size else math.nan
