"""The violin figure of plot_sweep.py (paper Fig. 2): one column per study, the violation
fraction on top and the path length below, one violin per privacy weight.

Each weight gets a violin (kernel density of the solved queries), a marker at the mean and a
line at the median, and its mean printed above; a weight without a solved query is marked
"no path", one whose values are all equal gets a flat bar.
"""

from __future__ import annotations

import math

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.lines import Line2D
from matplotlib.patches import Patch
from matplotlib.transforms import blended_transform_factory

from .layout import (TICK_FONT_SIZE, add_legend, add_title, fit_panels_below, header_pad,
                     style_axes)
from .sweep_data import Study, roadmap_count, roadmap_means, solved_counts, solved_values
from .weights import (AGNOSTIC, KIND_COLOURS, KIND_TEXT_COLOURS, KINDS, PRESERVING, VIOLATING,
                      format_weight, weight_kind)

KIND_LEGEND = {
    AGNOSTIC: "privacy-agnostic (|w| = 1)",
    PRESERVING: "privacy-preserving (w > 1)",
    VIOLATING: "privacy-violating (w < −1)",
}

METRICS = (  # (runs.csv column, y-axis label)
    ("violation_fraction", "violation fraction"),
    ("length", "path length"),
)

COLUMN_WIDTH_IN = 3.6   # figure width per study
PANEL_HEIGHT_IN = 2.5   # height of one panel row
VIOLIN_WIDTH = 0.8      # in x-slot units (one slot per weight)
MEDIAN_HALF_WIDTH = 0.2
FLAT_HALF_WIDTH = 0.3
DATA_TOP_FRACTION = 0.86  # data occupies the lower part of a panel; the means sit above it
MEAN_TEXT_Y = 0.95        # axes fraction of the printed means
MEAN_FONT_SIZE = 8
NO_DATA_COLOUR = "#555555"
ROADMAP_DOT_SPREAD = 0.28  # per-roadmap means spread over x ± this, beside the violin
ROADMAP_DOT_SIZE = 9


def format_mean_label(value: float) -> str:
    """A mean as printed above a violin: 3 significant digits, at most 6 characters so that the
    labels of neighbouring weights do not run into each other.

    "0.135", "0.0683", "12.3", "1234"; below 0.01 two significant digits ("0.0031"); below
    0.001 a short exponent ("1.2e-4"); exactly 0 as "0".
    """
    if value is None or not math.isfinite(value):
        return "–"
    magnitude = abs(value)
    if magnitude == 0:
        text = "0"
    elif magnitude < 1e-3:
        mantissa, exponent = f"{value:.1e}".split("e")
        text = f"{mantissa}e{int(exponent)}"
    elif magnitude < 1e-2:
        text = f"{value:.2g}"
    elif magnitude >= 1e3:
        text = f"{value:.0f}"
    else:
        text = f"{value:.3g}"
    return text.replace("-", "−")


def draw_distribution(ax, x: float, values: np.ndarray, colour: str) -> None:
    """One weight's values at slot x: a violin (or a flat bar when they do not vary), the mean
    as a marker and the median as a line."""
    if values.size >= 2 and np.ptp(values) > 0:
        parts = ax.violinplot([values], positions=[x], widths=VIOLIN_WIDTH, points=200,
                              showmeans=False, showmedians=False, showextrema=False)
        for body in parts["bodies"]:
            body.set_facecolor(colour)
            body.set_edgecolor(colour)
            body.set_alpha(0.55)
            body.set_linewidth(0.8)
    else:
        ax.hlines(values[0], x - FLAT_HALF_WIDTH, x + FLAT_HALF_WIDTH, colors=colour,
                  linewidth=3.0, alpha=0.8, zorder=2)
    median = float(np.median(values))
    ax.hlines(median, x - MEDIAN_HALF_WIDTH, x + MEDIAN_HALF_WIDTH, colors="black",
              linewidth=1.2, zorder=3)
    ax.plot([x], [float(values.mean())], marker="o", markersize=5, markerfacecolor="white",
            markeredgecolor="black", markeredgewidth=1.0, linestyle="none", zorder=4)


def draw_roadmap_means(ax, x: float, means: np.ndarray, colour: str) -> None:
    """Each roadmap's mean as a small dot, spread evenly across the slot (seed order), so the
    spread between roadmaps shows beside the spread between queries."""
    means = means[np.isfinite(means)]
    if means.size == 0:
        return
    offsets = np.linspace(-ROADMAP_DOT_SPREAD, ROADMAP_DOT_SPREAD, means.size) \
        if means.size > 1 else np.zeros(1)
    # Under the mean's marker (zorder 4), over the violin and the median.
    ax.scatter(x + offsets, means, s=ROADMAP_DOT_SIZE, marker="D", facecolor=colour,
               edgecolor="black", linewidth=0.5, zorder=3.5)


def set_value_limits(ax, column: str, low: float, high: float) -> None:
    """Y limits leaving a band above the data for the printed means.

    The violation fraction spans 0..1; the path length spans the data (bottom clipped at 0).
    """
    if column == "violation_fraction":
        low, high = 0.0, 1.0
        ax.set_yticks([0.0, 0.25, 0.5, 0.75, 1.0])
    elif not (math.isfinite(low) and math.isfinite(high)):
        low, high = 0.0, 1.0
    elif high - low <= 0:
        low, high = max(0.0, low - 0.5 * max(abs(low), 1.0)), high + 0.5 * max(abs(high), 1.0)
    else:
        pad = 0.04 * (high - low)
        low = max(0.0, low - pad) if low >= 0 else low - pad
    bottom = low - 0.03 * (high - low)
    top = bottom + (high - bottom) / DATA_TOP_FRACTION
    ax.set_ylim(bottom, top)


def draw_slots(ax, column: str, slots) -> None:
    """The distributions of one panel, slot x = 0, 1, … each (values, kind): a violin coloured
    by the kind (or "no path" without values), its mean printed above; then the y limits."""
    text_transform = blended_transform_factory(ax.transData, ax.transAxes)
    low, high = math.inf, -math.inf
    for x, (values, kind) in enumerate(slots):
        if values.size == 0:
            ax.text(x, 0.45, "no path", transform=text_transform, rotation=90, ha="center",
                    va="center", fontsize=8, style="italic", color=NO_DATA_COLOUR)
            mean_text = "–"
        else:
            draw_distribution(ax, x, values, KIND_COLOURS[kind])
            low, high = min(low, float(values.min())), max(high, float(values.max()))
            mean_text = format_mean_label(float(values.mean()))
        ax.text(x, MEAN_TEXT_Y, mean_text, transform=text_transform, ha="center", va="center",
                fontsize=MEAN_FONT_SIZE,
                color=KIND_TEXT_COLOURS[kind] if values.size else NO_DATA_COLOUR)
    set_value_limits(ax, column, low, high)


def draw_panel(ax, study: Study, column: str, ylabel: str | None, bottom_row: bool) -> None:
    """One panel: all weights of a study for one metric, with the means printed on top."""
    draw_slots(ax, column, [(solved_values(study.runs, weight, column), weight_kind(weight))
                            for weight in study.weights])
    for x, weight in enumerate(study.weights):
        draw_roadmap_means(ax, x, roadmap_means(study.runs, weight, column),
                           KIND_COLOURS[weight_kind(weight)])

    ax.set_xlim(-0.6, len(study.weights) - 0.4)
    ax.set_xticks(range(len(study.weights)))
    tick_labels = []
    for weight in study.weights:
        label = format_weight(weight)
        solved, total = solved_counts(study.runs, weight)
        if bottom_row and solved < total:
            label += "\n" + solved_text(solved, total)
        tick_labels.append(label)
    ax.set_xticklabels(tick_labels, fontsize=TICK_FONT_SIZE)
    for tick, weight in zip(ax.get_xticklabels(), study.weights):
        tick.set_color(KIND_TEXT_COLOURS[weight_kind(weight)])
    style_axes(ax, grid_axis="y")
    if bottom_row:
        ax.set_xlabel("privacy weight w", fontsize=9)
    if ylabel:
        ax.set_ylabel(ylabel, fontsize=9.5)


def solved_text(solved: int, total: int) -> str:
    """How many queries of a weight were solved, short enough for its tick: "97/100", or a
    share for pooled replicates ("99.9%" of 1500), whose counts would run into each other."""
    if total < 1000:
        return f"{solved}/{total}"
    share = 100.0 * solved / total
    return f"{min(share, 99.9):.1f}%"


def legend_handles(kind_legend: dict | None = None, roadmaps: int = 1) -> list:
    """The weight kinds' colours (named by kind_legend, KIND_LEGEND by default), then what the
    marker and the line mean, and with several roadmaps what their dots mean."""
    names = kind_legend or KIND_LEGEND
    handles = [Patch(facecolor=KIND_COLOURS[k], edgecolor=KIND_COLOURS[k], alpha=0.55,
                     label=names[k]) for k in KINDS]
    handles.append(Line2D([], [], marker="o", markersize=5, markerfacecolor="white",
                          markeredgecolor="black", linestyle="none", label="mean (printed above)"))
    handles.append(Line2D([], [], color="black", linewidth=1.2, label="median"))
    if roadmaps > 1:
        handles.append(Line2D([], [], marker="D", markersize=4, markerfacecolor="#bbbbbb",
                              markeredgecolor="black", markeredgewidth=0.5, linestyle="none",
                              label=f"mean of one roadmap ({roadmaps} seeds)"))
    return handles


def build_figure(studies: list[Study], title: str | None):
    """The whole figure: one column per study, violation fraction on top, path length below."""
    ncols = len(studies)
    fig, axes = plt.subplots(2, ncols, squeeze=False,
                             figsize=(COLUMN_WIDTH_IN * ncols + 0.5, 2 * PANEL_HEIGHT_IN + 1.0))
    for col, study in enumerate(studies):
        for row, (column, ylabel) in enumerate(METRICS):
            ax = axes[row][col]
            draw_panel(ax, study, column, ylabel if col == 0 else None, row == len(METRICS) - 1)
        axes[0][col].set_title(study.title, fontsize=10)

    handles = legend_handles(roadmaps=max(roadmap_count(s.runs) for s in studies))
    pad = header_pad(fig)
    top = add_title(fig, title, 12, 1.0, pad)  # the title and legend sit above the panels
    # As few legend rows as fit the figure's width.
    top = add_legend(fig, handles, top, (len(handles), 3, 2, 1)) - pad
    fit_panels_below(fig, axes[0], top)
    fig.align_xlabels(axes[-1])
    return fig
