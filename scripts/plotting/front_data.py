"""Reading a front folder (curves.csv, fronts.csv, manifest.json) for plot_fronts.py, and the
sweep folder whose weights its figure marks.

curves.csv holds the mean and median violation fraction and length ratio as exact step
functions of the privacy weight w (one row per step, `w_from` to `w_to`, signed); fronts.csv
each query's front points, the hull's (supported 1) with their intervals of w.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from .errors import PlotError
from .io import manifest_title, open_csv, read_manifest
from .sweep_data import read_runs
from .tables import finite_values

CURVE_COLUMNS = ("side", "w_from", "w_to", "solved", "violation_fraction_mean",
                 "violation_fraction_median", "length_ratio_mean", "length_ratio_median")
FRONT_COLUMNS = ("query", "point", "solved", "supported", "violation_fraction", "length_ratio")


@dataclass
class FrontStudy:
    """One front folder: its step curves, its front points, the sweep's means to mark."""

    folder: Path
    title: str
    curves: pd.DataFrame
    points: pd.DataFrame
    sweep_means: pd.DataFrame | None  # weight, violation_fraction, length_ratio


def read_table(path: Path, columns: tuple[str, ...]) -> pd.DataFrame:
    """A CSV with the columns checked; "inf" and "-inf" read as numbers."""
    table = open_csv(path)
    missing = [c for c in columns if c not in table.columns]
    if missing:
        raise PlotError(f"{path}: missing column(s): {', '.join(missing)}")
    return table


def sweep_means(folder: Path) -> pd.DataFrame:
    """Per weight of a sweep folder's runs.csv: the mean violation fraction and length ratio of
    its solved queries."""
    runs = read_runs(folder, need_table=True)
    rows = []
    for weight, group in runs[runs["solved"]].groupby("weight"):
        rows.append({"weight": float(weight),
                     "violation_fraction": float(np.mean(finite_values(group["violation_fraction"]))),
                     "length_ratio": float(np.mean(finite_values(group["length_ratio"])))})
    return pd.DataFrame(rows, columns=["weight", "violation_fraction", "length_ratio"])


def load_front(folder: str, label: str | None, sweep: str | None) -> FrontStudy:
    """Read one front folder (and the sweep folder whose weights to mark) into a FrontStudy."""
    path = Path(folder)
    if not path.is_dir():
        raise PlotError(f"no such front folder: {path}")
    curves = read_table(path / "curves.csv", CURVE_COLUMNS)
    if curves.empty:
        raise PlotError(f"{path / 'curves.csv'}: no rows")
    points = read_table(path / "fronts.csv", FRONT_COLUMNS)
    title = label or manifest_title(read_manifest(path)) or path.resolve().name
    means = sweep_means(Path(sweep)) if sweep else None
    return FrontStudy(folder=path, title=title, curves=curves, points=points, sweep_means=means)
