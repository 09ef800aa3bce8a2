"""Reading a crowd study folder (runs.csv, instances.csv, manifest.json) for plot_crowds.py.

Every value is checked (columns present, finite numbers, integers where they must be, no
repeated key) so that a broken file fails with its line number instead of a wrong figure.
Only the paths planned with occlusion are kept: the figure and table are about them.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from .errors import PlotError
from .io import manifest_title, open_csv, read_manifest
from .weights import ordered_weights, too_small

RUNS_FILE = "runs.csv"
INSTANCES_FILE = "instances.csv"
OCCLUSION_PLANNER = "occlusion"
RUN_KEY = ("crowd_size", "crowd_seed", "query", "weight", "planner")
RUN_COLUMNS = RUN_KEY + ("solved", "violation_fraction", "length", "overestimate")
RUN_NUMERIC = ("crowd_size", "crowd_seed", "query", "weight", "solved", "violation_fraction",
               "length", "overestimate")
RUN_INTEGER = ("crowd_size", "crowd_seed", "query")
INSTANCE_KEY = ("crowd_size", "crowd_seed")
INSTANCE_COLUMNS = INSTANCE_KEY + ("violating_length_fraction",
                                   "violating_length_fraction_unoccluded")
INSTANCE_INTEGER = INSTANCE_KEY


@dataclass
class CrowdStudy:
    """One crowd study folder: the occlusion-planned runs, the instances and a title."""

    folder: Path
    title: str
    runs: pd.DataFrame             # planner == "occlusion" only
    instances: pd.DataFrame | None
    sizes: list[int]
    weights: list[float]


def read_table(path: Path, columns: tuple[str, ...], numeric: tuple[str, ...],
               integer: tuple[str, ...]) -> pd.DataFrame:
    """Load a CSV, check that the named columns exist and hold finite numbers (integers where
    asked), and return it with a `line` column giving each row's line in the file."""
    # Blank lines are kept (as empty rows, dropped below) so that row i is line i + 2.
    table = open_csv(path, skip_blank_lines=False, dtype=str, keep_default_na=False)
    missing = [column for column in columns if column not in table.columns]
    if missing:
        raise PlotError(f"{path}: missing column(s): {', '.join(missing)}")
    table = table.fillna("").apply(lambda column: column.str.strip())
    table["line"] = np.arange(len(table)) + 2
    table = table[(table.drop(columns="line") != "").any(axis=1)].copy()
    if table.empty:
        raise PlotError(f"{path}: no rows")
    for column in numeric:
        text = table[column]
        numbers = pd.to_numeric(text.where(text != ""), errors="coerce")
        bad = (numbers.isna() & (text != "")) | np.isinf(numbers)
        if column in integer:
            bad |= numbers.isna() | (numbers.notna() & (numbers != np.round(numbers)))
        if bad.any():
            row = table[bad].iloc[0]
            what = "an integer" if column in integer else "a finite number"
            raise PlotError(f"{path}:{row['line']}: column {column}: "
                            f"'{row[column]}' is not {what}")
        table[column] = numbers
    for column in integer:
        table[column] = table[column].astype(np.int64)
    return table


def check_unique(table: pd.DataFrame, key: tuple[str, ...], path: Path) -> None:
    """Fail on two rows with the same key (they would be counted twice)."""
    duplicated = table.duplicated(list(key), keep=False)
    if duplicated.any():
        rows = table[duplicated]
        first = rows.iloc[0]
        same = rows[(rows[list(key)] == first[list(key)]).all(axis=1)]
        lines = " and ".join(str(line) for line in same["line"].iloc[:2])
        described = ", ".join(f"{column} {first[column]}" for column in key)
        raise PlotError(f"{path}:{lines}: duplicate rows for {described}")


def check_sizes(table: pd.DataFrame, path: Path) -> None:
    """Crowd sizes must be >= 0 (0 is drawn on a linear stretch of the axis)."""
    negative = table[table["crowd_size"] < 0]
    if not negative.empty:
        row = negative.iloc[0]
        raise PlotError(f"{path}:{row['line']}: column crowd_size: {row['crowd_size']} < 0")


def read_runs(folder: Path) -> pd.DataFrame:
    """runs.csv, checked, restricted to the paths planned with occlusion."""
    path = folder / RUNS_FILE
    runs = read_table(path, RUN_COLUMNS, RUN_NUMERIC, RUN_INTEGER)
    empty_weight = runs[runs["weight"].isna()]
    if not empty_weight.empty:
        raise PlotError(f"{path}:{empty_weight['line'].iloc[0]}: column weight: empty")
    small = runs[too_small(runs["weight"])]
    if not small.empty:
        row = small.iloc[0]
        raise PlotError(f"{path}:{row['line']}: column weight: {row['weight']:g} has |w| < 1")
    bad_solved = runs[runs["solved"].notna() & ~runs["solved"].isin([0, 1])]
    if not bad_solved.empty:
        row = bad_solved.iloc[0]
        raise PlotError(f"{path}:{row['line']}: column solved: '{row['solved']:g}' is not 0/1")
    check_sizes(runs, path)
    check_unique(runs, RUN_KEY, path)
    runs["solved"] = runs["solved"].fillna(0).astype(bool)
    occlusion = runs[runs["planner"] == OCCLUSION_PLANNER].copy()
    if occlusion.empty:
        found = ", ".join(sorted(set(runs["planner"]))) or "none"
        raise PlotError(f"{path}: no rows with planner '{OCCLUSION_PLANNER}' "
                        f"(planners found: {found})")
    return occlusion


def read_instances(folder: Path) -> pd.DataFrame | None:
    """instances.csv, checked; None when the folder has none."""
    path = folder / INSTANCES_FILE
    if not path.exists():
        return None
    instances = read_table(path, INSTANCE_COLUMNS, INSTANCE_COLUMNS, INSTANCE_INTEGER)
    check_sizes(instances, path)
    check_unique(instances, INSTANCE_KEY, path)
    return instances


def study_title(manifest: dict) -> str | None:
    """The figure title from the manifest: `title`, else `study` joined with scene and group."""
    title = manifest.get("title")
    if isinstance(title, str) and title.strip():
        return title.strip()
    parts = []
    study = manifest.get("study")
    if isinstance(study, str) and study.strip():
        parts.append(study.strip())
    rest = manifest_title({key: manifest[key] for key in ("scene", "group") if key in manifest})
    if rest:
        parts.append(rest)
    return " · ".join(parts) if parts else None


def load_study(folder: str) -> CrowdStudy:
    """Read a crowd study folder."""
    path = Path(folder)
    if not path.is_dir():
        raise PlotError(f"no such crowd study folder: {path}")
    runs = read_runs(path)
    instances = read_instances(path)
    title = study_title(read_manifest(path)) or path.resolve().name
    sizes = set(int(size) for size in runs["crowd_size"])
    if instances is not None:
        sizes |= set(int(size) for size in instances["crowd_size"])
    return CrowdStudy(folder=path, title=title, runs=runs, instances=instances,
                      sizes=sorted(sizes), weights=ordered_weights(runs["weight"]))
