"""Reading a planner study folder (runs.csv, summary.json) for plot_planners.py.

The figure is computed from runs.csv alone: one group per (planner, objective, weight) in the
order the rows first name them, which is the order the study ran them in.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from .errors import PlotError
from .io import numeric_columns, open_csv, read_json, require_rows
from .tables import finite_values

RUNS_FILE = "runs.csv"
REQUIRED_COLUMNS = ("planner", "objective", "weight", "query", "solved", "violation_fraction",
                    "length_ratio")
NUMERIC_COLUMNS = ("weight", "solved", "violation_fraction", "length_ratio")


@dataclass
class Group:
    """The runs of one planner under one objective."""

    planner: str
    objective: str  # "length" or "privacy"
    weight: float   # 1 for length
    runs: pd.DataFrame = field(repr=False)

    def values(self, column: str) -> np.ndarray:
        """The finite values of a column over the solved runs."""
        return finite_values(self.runs.loc[self.runs["solved"], column])

    def solved(self) -> tuple[int, int]:
        """(solved runs, runs)."""
        return int(self.runs["solved"].sum()), len(self.runs)


@dataclass
class PlannerStudy:
    """One planner study folder: its groups and the title of its figure column."""

    folder: Path
    title: str
    groups: list[Group]


def read_runs(folder: Path) -> pd.DataFrame:
    """Load and check runs.csv: required columns present, numbers numeric."""
    path = folder / RUNS_FILE
    runs = open_csv(path, dtype={"planner": str, "objective": str})
    require_rows(runs, REQUIRED_COLUMNS, path)
    numeric_columns(runs, NUMERIC_COLUMNS, path)
    runs["solved"] = runs["solved"].fillna(0).astype(bool)
    return runs


def load_planner_study(folder: str, label: str | None) -> PlannerStudy:
    """Read one planner study folder, titled by label or the folder name and its camera
    (summary.json's "camera", e.g. "rays 1024, occlusion on", when the file is there)."""
    path = Path(folder)
    if not path.is_dir():
        raise PlotError(f"no such planner study folder: {path}")
    runs = read_runs(path)
    keys = list(dict.fromkeys(zip(runs["planner"], runs["objective"], runs["weight"])))
    groups = [Group(planner, objective, float(weight),
                    runs[(runs["planner"] == planner) & (runs["objective"] == objective)
                         & (runs["weight"] == weight)])
              for planner, objective, weight in keys]
    title = label
    if title is None:
        camera = read_json(path / "summary.json").get("camera")
        title = path.resolve().name + (f" · {camera}" if isinstance(camera, str) else "")
    return PlannerStudy(folder=path, title=title, groups=groups)
