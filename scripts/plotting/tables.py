"""Markdown tables printed by --table, and the numbers in their cells.

Both scripts print one table per study: a "### title" heading, an optional note, then
right-aligned columns. Values are shown to 3 significant digits, a dash when undefined.
"""

from __future__ import annotations

import math

import numpy as np

DASH = "–"


def format_value(value: float) -> str:
    """A mean to 3 significant digits for the tables ("0.12", "0.00312", "12.3"); a dash when
    undefined."""
    if value is None or not math.isfinite(value):
        return DASH
    return f"{value:.3g}"


def finite_values(column) -> np.ndarray:
    """A column's (or array's) finite values as floats; NaN (an empty cell) and inf dropped."""
    values = np.asarray(column, dtype=float)
    return values[np.isfinite(values)]


def summary_cell(values: np.ndarray, statistic) -> str:
    """statistic(values) formatted for a table cell; a dash when there are no values."""
    return format_value(float(statistic(values))) if values.size else DASH


def markdown_table(title: str, header: list[str], rows: list[list[str]],
                   note: str | None = None) -> str:
    """A "### title" heading, the note (when given) as a paragraph, and the table with every
    column right-aligned."""
    lines = [f"### {title}", ""]
    if note:
        lines += [note, ""]
    lines += ["| " + " | ".join(header) + " |",
              "| " + " | ".join("---:" for _ in header) + " |"]
    lines += ["| " + " | ".join(row) + " |" for row in rows]
    return "\n".join(lines)
