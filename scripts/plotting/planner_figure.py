"""The violin figure of plot_planners.py: one column per planner study, the violation fraction
on top and the length ratio below, one violin per planner × objective.

Violins, means and medians are drawn as in the sweep figure (sweep_figure.py); the colour is
the objective's kind: path length grey, privacy-preserving weights blue, violating vermillion.
A group without a solved run is marked "no path"; the bottom tick labels show solved/total
when some runs were not solved.
"""

from __future__ import annotations

import matplotlib.pyplot as plt

from .layout import (TICK_FONT_SIZE, add_legend, add_title, fit_panels_below, header_pad,
                     style_axes)
from .planner_data import Group, PlannerStudy
from .sweep_figure import draw_slots, legend_handles
from .weights import AGNOSTIC, KIND_TEXT_COLOURS, PRESERVING, VIOLATING, format_weight, weight_kind

KIND_LEGEND = {
    AGNOSTIC: "path length objective",
    PRESERVING: "privacy objective, w > 1 (preserving)",
    VIOLATING: "privacy objective, w < −1 (violating)",
}

METRICS = (  # (runs.csv column, y-axis label)
    ("violation_fraction", "violation fraction"),
    ("length_ratio", "length ÷ roadmap's shortest"),
)

SLOT_WIDTH_IN = 0.75   # figure width per planner × objective
PANEL_HEIGHT_IN = 2.5  # height of one panel row


def group_kind(group: Group) -> str:
    """The colour class of a group: its objective's weight kind (length is agnostic)."""
    return AGNOSTIC if group.objective == "length" else weight_kind(group.weight)


def group_label(group: Group) -> str:
    """A tick label: the planner, then its objective ("length" or "w = 5")."""
    objective = "length" if group.objective == "length" else f"w = {format_weight(group.weight)}"
    return f"{group.planner}\n{objective}"


def draw_panel(ax, study: PlannerStudy, column: str, ylabel: str | None,
               bottom_row: bool) -> None:
    """One panel: every group of a study for one metric, with the means printed on top."""
    draw_slots(ax, column, [(group.values(column), group_kind(group)) for group in study.groups])
    ax.set_xlim(-0.6, len(study.groups) - 0.4)
    ax.set_xticks(range(len(study.groups)))
    labels = []
    for group in study.groups:
        solved, total = group.solved()
        suffix = f"\n{solved}/{total}" if bottom_row and solved < total else ""
        labels.append(group_label(group) + suffix if bottom_row else "")
    ax.set_xticklabels(labels, fontsize=TICK_FONT_SIZE, rotation=90 if bottom_row else 0)
    for tick, group in zip(ax.get_xticklabels(), study.groups):
        tick.set_color(KIND_TEXT_COLOURS[group_kind(group)])
    style_axes(ax, grid_axis="y")
    if ylabel:
        ax.set_ylabel(ylabel, fontsize=9.5)


def build_figure(studies: list[PlannerStudy], title: str | None):
    """The whole figure: one column per study, violation fraction on top, length ratio below."""
    widths = [max(2, len(study.groups)) for study in studies]
    fig, axes = plt.subplots(2, len(studies), squeeze=False,
                             gridspec_kw={"width_ratios": widths},
                             figsize=(SLOT_WIDTH_IN * sum(widths) + 1.5,
                                      2 * PANEL_HEIGHT_IN + 2.0))
    for col, study in enumerate(studies):
        for row, (column, ylabel) in enumerate(METRICS):
            draw_panel(axes[row][col], study, column, ylabel if col == 0 else None,
                       row == len(METRICS) - 1)
        axes[0][col].set_title(study.title, fontsize=10)
    pad = header_pad(fig)
    top = add_title(fig, title, 12, 1.0, pad)
    handles = legend_handles(KIND_LEGEND)
    top = add_legend(fig, handles, top, (len(handles), 3, 2, 1)) - pad
    fit_panels_below(fig, axes[0], top)
    return fig
