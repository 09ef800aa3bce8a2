"""The --table output of plot_sweep.py: per study and weight the means over the solved queries
(violation fraction, length, length ratio) and solved/total."""

from __future__ import annotations

import numpy as np

from .sweep_data import Study, solved_counts, solved_values
from .tables import markdown_table, summary_cell

HEADER = ["weight", "violation fraction (mean)", "length (mean)", "length ratio (mean)",
          "solved"]
MEAN_COLUMNS = ("violation_fraction", "length", "length_ratio")


def study_table(study: Study) -> str:
    """A markdown table of one study: per weight the means over solved queries and solved/total."""
    rows = []
    for weight in study.weights:
        cells = [f"{weight:g}"]
        cells += [summary_cell(solved_values(study.runs, weight, column), np.mean)
                  for column in MEAN_COLUMNS]
        solved, total = solved_counts(study.runs, weight)
        cells.append(f"{solved}/{total}")
        rows.append(cells)
    return markdown_table(study.title, HEADER, rows)
