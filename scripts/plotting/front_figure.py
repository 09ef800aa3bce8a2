"""The figure of plot_fronts.py: every privacy weight at once, one column per study.

  (a) mean violation fraction and (b) mean length ratio (to the agnostic path) as exact step
      functions of w over [-100, -1] and [1, 100]: the continuous version of the paper's
      Fig. 2; the sweep's weights are marked with its own means;
  (c) the trade-off of every query: its hull vertices (length ratio, violation fraction)
      joined by thin lines, and the median over queries at each w (thick, by side).

The w axis is sign(w)·log10|w|: the violating side left, the preserving side right, both
agnostic weights (w = ±1) at the centre.
"""

from __future__ import annotations

import math

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.lines import Line2D

from .front_data import FrontStudy
from .layout import TICK_FONT_SIZE, add_legend, add_title, fit_panels_below, header_pad, style_axes
from .weights import AGNOSTIC, KIND_COLOURS, PRESERVING, VIOLATING, format_weight, weight_kind

W_LIMIT = 100.0
COLUMN_WIDTH_IN = 3.6
PANEL_HEIGHT_IN = 2.4
TICK_WEIGHTS = (1, 2, 5, 10, 100)  # labelled; 20 and 50 get unlabelled ticks
MINOR_WEIGHTS = (3, 4, 20, 30, 40, 50)
QUERY_LINE = {"color": "#9a9a9a", "linewidth": 0.5, "alpha": 0.35}
SIDES = ((PRESERVING, "preserving"), (VIOLATING, "violating"))


def axis_x(weight: float) -> float:
    """A weight's position on the w axis."""
    return math.copysign(math.log10(abs(weight)), weight)


def side_steps(curves, side: str, column: str) -> tuple[np.ndarray, np.ndarray]:
    """The step function of one side up to |w| = W_LIMIT as points to draw (x, y)."""
    rows = curves[curves["side"] == side]
    sign = 1.0 if side == "preserving" else -1.0
    xs, ys = [], []
    for _, row in rows.iterrows():
        low, high = abs(row["w_from"]), min(abs(row["w_to"]), W_LIMIT)
        if low >= W_LIMIT or not np.isfinite(row[column]):
            continue
        xs += [sign * math.log10(low), sign * math.log10(high)]
        ys += [row[column], row[column]]
    return np.array(xs), np.array(ys)


def draw_curve_panel(ax, study: FrontStudy, metric: str, ylabel: str | None) -> None:
    """One metric's mean over w on both sides, with the sweep's means marked."""
    for kind, side in SIDES:
        x, y = side_steps(study.curves, side, f"{metric}_mean")
        ax.plot(x, y, color=KIND_COLOURS[kind], linewidth=1.5, zorder=3)
    if study.sweep_means is not None:
        for _, row in study.sweep_means.iterrows():
            w = row["weight"]
            if abs(w) <= W_LIMIT:
                ax.plot([axis_x(w)], [row[metric]], marker="o", markersize=4.5,
                        markerfacecolor="white", markeredgecolor="black", zorder=4,
                        linestyle="none")
    ticks = sorted({axis_x(s * w) for w in TICK_WEIGHTS for s in (1, -1)})
    ax.set_xticks(ticks)
    ax.set_xticklabels(["±1" if t == 0 else format_weight(math.copysign(10 ** abs(t), t))
                        for t in ticks], fontsize=TICK_FONT_SIZE - 1.5)
    ax.set_xticks(sorted(axis_x(s * w) for w in MINOR_WEIGHTS for s in (1, -1)), minor=True)
    ax.set_xlim(-2.05, 2.05)
    ax.axvline(0.0, color=KIND_COLOURS[AGNOSTIC], linewidth=0.8, zorder=1)
    style_axes(ax)
    if metric == "violation_fraction":
        ax.set_ylim(-0.02, 1.02)
    if ylabel:
        ax.set_ylabel(ylabel, fontsize=9.5)


def draw_trade_off_panel(ax, study: FrontStudy, ylabel: str | None) -> None:
    """Every query's hull (thin) and the median at each w, by side."""
    hull = study.points[(study.points["solved"] == 1) & (study.points["supported"] == 1)]
    for _, query in hull.groupby("query"):
        ax.plot(query["length_ratio"], query["violation_fraction"], **QUERY_LINE, zorder=2)
    for kind, side in SIDES:
        rows = study.curves[(study.curves["side"] == side) &
                            (study.curves["w_from"].abs() < W_LIMIT)]
        ax.plot(rows["length_ratio_median"], rows["violation_fraction_median"],
                color=KIND_COLOURS[kind], linewidth=2.0, drawstyle="steps-post", zorder=3)
    style_axes(ax)
    ax.set_ylim(-0.02, 1.02)
    # A few queries' detours run far out; the axis ends where 98% of the hulls' points do.
    ratios = hull["length_ratio"].to_numpy(dtype=float)
    ratios = ratios[np.isfinite(ratios)]
    if ratios.size:
        ax.set_xlim(0.97, max(1.2, float(np.quantile(ratios, 0.98))) * 1.03)
    ax.set_xlabel("length ratio (to the shortest path)", fontsize=9)
    if ylabel:
        ax.set_ylabel(ylabel, fontsize=9.5)


def legend_handles() -> list:
    return [Line2D([], [], color=KIND_COLOURS[PRESERVING], linewidth=1.5,
                   label="privacy-preserving w > 1"),
            Line2D([], [], color=KIND_COLOURS[VIOLATING], linewidth=1.5,
                   label="privacy-violating w < −1"),
            Line2D([], [], marker="o", markersize=4.5, markerfacecolor="white",
                   markeredgecolor="black", linestyle="none", label="the sweep's weights (its means)"),
            Line2D([], [], **QUERY_LINE, label="one query's hull")]


def build_figure(studies: list[FrontStudy], title: str | None):
    """The whole figure: per study, the mean curves over w and the trade-offs."""
    ncols = len(studies)
    fig, axes = plt.subplots(3, ncols, squeeze=False,
                             figsize=(COLUMN_WIDTH_IN * ncols + 0.5, 3 * PANEL_HEIGHT_IN + 1.2))
    for col, study in enumerate(studies):
        first = col == 0
        draw_curve_panel(axes[0][col], study, "violation_fraction",
                         "mean violation fraction" if first else None)
        draw_curve_panel(axes[1][col], study, "length_ratio",
                         "mean length ratio" if first else None)
        axes[1][col].set_xlabel("privacy weight w", fontsize=9)
        draw_trade_off_panel(axes[2][col], study, "violation fraction" if first else None)
        axes[0][col].set_title(study.title, fontsize=10)
    handles = legend_handles()
    pad = header_pad(fig)
    top = add_title(fig, title, 12, 1.0, pad)
    top = add_legend(fig, handles, top, (len(handles), 2, 1)) - pad
    fit_panels_below(fig, axes[0], top)
    return fig
