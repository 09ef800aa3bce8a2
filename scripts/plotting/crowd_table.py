"""The --table output of plot_crowds.py: per crowd size and weight the median violation
fraction and median overestimate of the solved occlusion-planned paths, and solved/total."""

from __future__ import annotations

import numpy as np

from .crowd_data import CrowdStudy
from .tables import finite_values, markdown_table, summary_cell

NOTE = ("Paths planned with occlusion; the violation fraction is the occlusion-aware camera's, "
        "the overestimate is the occlusion-free model's minus it.")
MEDIAN_COLUMNS = ("violation_fraction", "overestimate")


def crowd_table(study: CrowdStudy) -> str:
    """A markdown table: per crowd size and weight the median violation fraction and median
    overestimate of the solved occlusion-planned paths, and solved/total."""
    header = ["people"]
    for weight in study.weights:
        name = f"w={weight:g}"
        header += [f"{name} violation (median)", f"{name} overestimate (median)",
                   f"{name} solved"]
    runs = study.runs
    rows = []
    for size in study.sizes:
        cells = [str(size)]
        for weight in study.weights:
            at = runs[(runs["crowd_size"] == size) & (runs["weight"] == weight)]
            solved = at[at["solved"]]
            cells += [summary_cell(finite_values(solved[column]), np.median)
                      for column in MEDIAN_COLUMNS]
            cells.append(f"{len(solved)}/{len(at)}")
        rows.append(cells)
    return markdown_table(study.title, header, rows, NOTE)
