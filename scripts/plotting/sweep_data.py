"""Reading a privacy-weight sweep folder (runs.csv, manifest.json) for plot_sweep.py.

Everything the figure and the table show is computed from runs.csv, so they always agree with
the raw runs; summary.json is not read.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from .errors import PlotError
from .io import manifest_title, numeric_columns, open_csv, read_manifest, require_rows
from .tables import finite_values
from .weights import ordered_weights, too_small

RUNS_FILE = "runs.csv"
REQUIRED_COLUMNS = ("query", "weight", "solved", "violation_fraction", "length")
TABLE_COLUMNS = ("length_ratio",)
NUMERIC_COLUMNS = ("weight", "solved", "violation_fraction", "length", "length_ratio")
# A study with replicates (`privmap run` with `replicates:`) pools them: these columns say which
# roadmap and query seed each row comes from.
REPLICATE_COLUMNS = ("roadmap_seed", "query_seed")


@dataclass
class Study:
    """One sweep folder: its runs and the title of its figure column."""

    folder: Path
    title: str
    runs: pd.DataFrame
    weights: list[float] = field(default_factory=list)


def read_runs(folder: Path, need_table: bool) -> pd.DataFrame:
    """Load and check runs.csv: required columns present, numbers numeric, |w| >= 1."""
    path = folder / RUNS_FILE
    runs = open_csv(path)
    require_rows(runs, REQUIRED_COLUMNS + (TABLE_COLUMNS if need_table else ()), path)
    numeric_columns(runs, NUMERIC_COLUMNS, path)
    if all(c in runs.columns for c in REPLICATE_COLUMNS):
        numeric_columns(runs, REPLICATE_COLUMNS, path)
    if runs["weight"].isna().any():
        raise PlotError(f"{path}: empty weight in {int(runs['weight'].isna().sum())} row(s)")
    small = runs.loc[too_small(runs["weight"]), "weight"]
    if not small.empty:
        raise PlotError(f"{path}: weight {small.iloc[0]:g} has |w| < 1")
    runs["solved"] = runs["solved"].fillna(0).astype(bool)
    return runs


def load_study(folder: str, label: str | None, need_table: bool) -> Study:
    """Read one sweep folder into a Study, titled by label, the manifest or the folder name."""
    path = Path(folder)
    if not path.is_dir():
        raise PlotError(f"no such sweep folder: {path}")
    runs = read_runs(path, need_table)
    title = label or manifest_title(read_manifest(path)) or path.resolve().name
    return Study(folder=path, title=title, runs=runs, weights=ordered_weights(runs["weight"]))


def solved_values(runs: pd.DataFrame, weight: float, column: str) -> np.ndarray:
    """The finite values of a column over the solved rows of one weight."""
    rows = runs[(runs["weight"] == weight) & runs["solved"]]
    return finite_values(rows[column])


def roadmap_count(runs: pd.DataFrame) -> int:
    """How many roadmaps the runs come from (1 without replicate columns)."""
    if "roadmap_seed" not in runs.columns:
        return 1
    return int(runs["roadmap_seed"].nunique())


def roadmap_means(runs: pd.DataFrame, weight: float, column: str) -> np.ndarray:
    """Each roadmap's mean of a column over its solved rows of one weight (roadmap seed
    order); empty without replicate columns or with a single roadmap."""
    if roadmap_count(runs) < 2:
        return np.array([])
    rows = runs[(runs["weight"] == weight) & runs["solved"]]
    means = rows.groupby("roadmap_seed", sort=True)[column].mean()
    return means.to_numpy(dtype=float)


def solved_counts(runs: pd.DataFrame, weight: float) -> tuple[int, int]:
    """(solved queries, all queries) of one weight."""
    rows = runs[runs["weight"] == weight]
    return int(rows["solved"].sum()), len(rows)
