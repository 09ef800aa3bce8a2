"""The figure of plot_crowds.py: privacy exposure over the crowd size, per privacy weight.

Panels (a) violation fraction, (b) path length and (c) the occlusion-free model's overestimate
of the occlusion-planned paths, one median line with an interquartile band per weight, and (d)
the violating share of the roadmap's length with occlusion on and off (when instances.csv is
present); all over the crowd size on a log2 axis. Weights of one kind get lighter (small |w|)
to darker (large |w|) shades of the kind's colour.
"""

from __future__ import annotations

import math

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.colors import to_hex, to_rgb
from matplotlib.lines import Line2D
from matplotlib.patches import Patch
from matplotlib.ticker import FixedLocator, NullLocator

from .crowd_data import CrowdStudy
from .crowd_stats import Curve, finite_max, finite_min, solved_runs, summarise
from .layout import (TICK_FONT_SIZE, add_legend, add_title, fit_panels_below, header_pad,
                     style_axes)
from .weights import (AGNOSTIC, KIND_COLOURS, KINDS, PRESERVING, VIOLATING, format_weight,
                      weight_kind)

PANEL_WIDTH_IN = 3.3
PANEL_HEIGHT_IN = 2.7
BAND_ALPHA = 0.2
LINE_WIDTH = 1.6
MEAN_LINE_WIDTH = 1.1
MARKER_SIZE = 4.5
KIND_MARKERS = {AGNOSTIC: "o", PRESERVING: "s", VIOLATING: "^"}
SHADE_RANGE = (-0.45, 0.35)  # lighten the smallest |w| of a kind, darken the largest
ROADMAP_SERIES = (  # (instances.csv column, legend label, colour, marker)
    ("violating_length_fraction", "occlusion-aware camera", "#222222", "o"),
    ("violating_length_fraction_unoccluded", "occlusion-free model", "#cc79a7", "D"),
)


def shade(colour: str, amount: float) -> str:
    """A colour lightened towards white (amount < 0) or darkened towards black (amount > 0)."""
    rgb = np.array(to_rgb(colour))
    target = np.zeros(3) if amount > 0 else np.ones(3)
    return to_hex(rgb + abs(amount) * (target - rgb))


def weight_colours(weights: list[float]) -> dict[float, str]:
    """A colour per weight: its kind's colour, in shades when a kind has several weights."""
    colours = {}
    for kind in KINDS:
        members = sorted((w for w in weights if weight_kind(w) == kind), key=abs)
        base = KIND_COLOURS[kind]
        if len(members) == 1:
            colours[members[0]] = base
        elif members:
            for weight, amount in zip(members, np.linspace(*SHADE_RANGE, len(members))):
                colours[weight] = shade(base, float(amount))
    return colours


def weight_label(weight: float) -> str:
    """A legend entry such as "w = −10 (violating)"."""
    return f"w = {format_weight(weight)} ({weight_kind(weight)})"


def draw_curve(ax, curve: Curve, colour: str, marker: str, mean: bool = False) -> None:
    """A median line with markers over an interquartile band; the mean dashed when asked.
    NaN entries (sizes without values) leave gaps; an isolated size, which a band cannot show,
    gets its interquartile range as a vertical bar."""
    ax.fill_between(curve.sizes, curve.low, curve.high, color=colour, alpha=BAND_ALPHA,
                    linewidth=0, zorder=1)
    present = np.isfinite(curve.median)
    before = np.concatenate(([False], present[:-1]))
    after = np.concatenate((present[1:], [False]))
    isolated = present & ~before & ~after
    if isolated.any():
        ax.vlines(curve.sizes[isolated], curve.low[isolated], curve.high[isolated],
                  color=colour, alpha=2 * BAND_ALPHA, linewidth=4, zorder=1)
    ax.plot(curve.sizes, curve.median, color=colour, linewidth=LINE_WIDTH, marker=marker,
            markersize=MARKER_SIZE, markeredgecolor="white", markeredgewidth=0.5, zorder=3)
    if mean:
        ax.plot(curve.sizes, curve.mean, color=colour, linewidth=MEAN_LINE_WIDTH,
                linestyle=(0, (4, 2)), zorder=2)
        if isolated.any():  # a lone mean has no line to draw: a short dash instead
            ax.plot(curve.sizes[isolated], curve.mean[isolated], color=colour, marker="_",
                    markersize=9, markeredgewidth=MEAN_LINE_WIDTH, linestyle="none", zorder=2)


def setup_size_axis(ax, sizes: list[int], bottom_row: bool) -> None:
    """Crowd size on a log2 axis, ticked at the sizes present; a 0 sits on a linear stretch."""
    if sizes[0] == 0:
        ax.set_xscale("symlog", base=2, linthresh=1, linscale=0.5)
        low = -0.3
    else:
        ax.set_xscale("log", base=2)
        low = sizes[0] / 2 ** 0.3
    ax.set_xlim(low, sizes[-1] * 2 ** 0.3)
    ax.xaxis.set_major_locator(FixedLocator(sizes))
    ax.xaxis.set_minor_locator(NullLocator())
    ax.set_xticklabels([str(size) for size in sizes], fontsize=TICK_FONT_SIZE)
    style_axes(ax)
    if bottom_row:
        ax.set_xlabel("people in the crowd", fontsize=9)


def set_fraction_limits(ax, top: float | None = None) -> None:
    """Y limits for a fraction: 0..1 when top is None, else 0..a little above top (≤ 1); a
    small margin below 0 keeps a line at 0 visible (and slightly negative noise inside)."""
    if top is None or not math.isfinite(top) or top <= 0:
        top = 1.0
    else:
        top = min(1.0, top * 1.08)
    ax.set_ylim(-0.03 * top, top * 1.02)


def finite_max(*arrays) -> float:
    """The largest finite value of the arrays; NaN when there is none."""
    values = np.concatenate([np.asarray(a, dtype=float).ravel() for a in arrays])
    values = values[np.isfinite(values)]
    return float(values.max()) if values.size else math.nan


def finite_min(*arrays) -> float:
    """The smallest finite value of the arrays; NaN when there is none."""
    values = np.concatenate([np.asarray(a, dtype=float).ravel() for a in arrays])
    values = values[np.isfinite(values)]
    return float(values.min()) if values.size else math.nan


def draw_weight_panel(ax, study: CrowdStudy, colours: dict[float, str], column: str,
                      mean: bool = False) -> list[Curve]:
    """One curve per weight of a runs.csv column; returns the curves (for the limits)."""
    curves = []
    for weight in study.weights:
        curve = summarise(solved_runs(study, weight), column, study.sizes)
        draw_curve(ax, curve, colours[weight], KIND_MARKERS[weight_kind(weight)], mean)
        curves.append(curve)
    return curves


def draw_violation(ax, study, colours) -> None:
    """(a) the true violation fraction of the paths planned with occlusion."""
    draw_weight_panel(ax, study, colours, "violation_fraction")
    set_fraction_limits(ax)
    ax.set_yticks([0.0, 0.25, 0.5, 0.75, 1.0])
    ax.set_title("(a) violation fraction", fontsize=9.5)
    ax.set_ylabel("violation fraction\n(occlusion-aware camera)", fontsize=9)


def draw_length(ax, study, colours) -> None:
    """(b) the length of the same paths."""
    curves = draw_weight_panel(ax, study, colours, "length")
    low = finite_min(*[c.low for c in curves], *[c.median for c in curves])
    high = finite_max(*[c.high for c in curves], *[c.median for c in curves])
    if math.isfinite(low) and math.isfinite(high) and high > low:
        pad = 0.06 * (high - low)
        ax.set_ylim(max(0.0, low - pad), high + pad)
    ax.set_title("(b) path length", fontsize=9.5)
    ax.set_ylabel("path length", fontsize=9)


def draw_overestimate(ax, study, colours) -> None:
    """(c) how much more the occlusion-free model says the same paths violate."""
    curves = draw_weight_panel(ax, study, colours, "overestimate", mean=True)
    high = finite_max(*[c.high for c in curves], *[c.mean for c in curves],
                      *[c.median for c in curves])
    low = finite_min(*[c.low for c in curves], *[c.mean for c in curves])
    set_fraction_limits(ax, high)
    if math.isfinite(low) and low < ax.get_ylim()[0]:
        ax.set_ylim(low - 0.03 * (ax.get_ylim()[1] - low), ax.get_ylim()[1])
    ax.axhline(0.0, color="#b0b0b0", linewidth=0.8, zorder=0)
    ax.set_title("(c) occlusion-free overestimate", fontsize=9.5)
    ax.set_ylabel("violation fraction overestimate\n(occlusion-free − occlusion-aware)",
                  fontsize=9)


def draw_roadmap(ax, study) -> None:
    """(d) the violating share of the roadmap's length, occlusion on and off."""
    highs = []
    for column, label, colour, marker in ROADMAP_SERIES:
        curve = summarise(study.instances, column, study.sizes)
        draw_curve(ax, curve, colour, marker)
        ax.lines[-1].set_label(label)
        highs.append(finite_max(curve.high, curve.median))
    set_fraction_limits(ax, max((h for h in highs if math.isfinite(h)), default=None))
    ax.legend(loc="upper left", fontsize=7.5, frameon=True, framealpha=0.85,
              edgecolor="#d0d0d0", handlelength=1.8)
    ax.set_title("(d) roadmap length violating", fontsize=9.5)
    ax.set_ylabel("share of roadmap length violating\n(median over crowds)", fontsize=9)


def legend_groups(study: CrowdStudy, colours: dict[float, str]) -> list[list]:
    """The figure legend in two parts: the weights, one column per kind (padded with blank
    entries, since a legend fills column by column), then what line, band and dashes mean."""
    columns = []
    for kind in KINDS:
        members = [w for w in study.weights if weight_kind(w) == kind]
        if members:
            columns.append([Line2D([], [], color=colours[w], linewidth=LINE_WIDTH,
                                   marker=KIND_MARKERS[kind], markersize=MARKER_SIZE,
                                   markeredgecolor="white", markeredgewidth=0.5,
                                   label=weight_label(w)) for w in members])
    rows = max(len(column) for column in columns)
    weights = []
    for column in columns:
        weights += column + [Line2D([], [], linestyle="none", label=" ")
                             for _ in range(rows - len(column))]
    styles = [
        Line2D([], [], color="#555555", linewidth=LINE_WIDTH,
               label="median over crowds × queries"),
        Patch(facecolor="#555555", alpha=BAND_ALPHA, linewidth=0, label="interquartile range"),
        Line2D([], [], color="#555555", linewidth=MEAN_LINE_WIDTH, linestyle=(0, (4, 2)),
               label="mean (c)"),
    ]
    return [weights, styles]


def unsolved_note(study: CrowdStudy) -> str | None:
    """A footnote naming, per weight, the crowd sizes with unsolved queries ("w = 10: 40/60 at
    32 people"); None when every query was solved."""
    runs = study.runs
    parts = []
    for weight in study.weights:
        rows = runs[runs["weight"] == weight]
        counts = rows.groupby("crowd_size")["solved"].agg(["sum", "count"])
        short = [f"{int(c['sum'])}/{int(c['count'])} at {size} people"
                 for size, c in counts.iterrows() if c["sum"] < c["count"]]
        if counts["sum"].sum() == 0:
            parts.append(f"w = {format_weight(weight)}: no path at any size")
        elif short:
            parts.append(f"w = {format_weight(weight)}: " + ", ".join(short))
    if not parts:
        return None
    return "unsolved queries are left out; solved/total where some failed: " + "; ".join(parts)


def build_figure(study: CrowdStudy, title: str | None, layout: str):
    """The figure: panels (a)-(c), and (d) when instances.csv is present."""
    colours = weight_colours(study.weights)
    drawers = [lambda ax: draw_violation(ax, study, colours),
               lambda ax: draw_length(ax, study, colours),
               lambda ax: draw_overestimate(ax, study, colours)]
    if study.instances is not None:
        drawers.append(lambda ax: draw_roadmap(ax, study))
    count = len(drawers)
    nrows, ncols = (2, 2) if layout == "grid" and count == 4 else (1, count)
    fig, axes = plt.subplots(nrows, ncols, squeeze=False,
                             figsize=(PANEL_WIDTH_IN * ncols + 0.4,
                                      PANEL_HEIGHT_IN * nrows + 0.9))
    flat = axes.ravel()
    for index, (ax, drawer) in enumerate(zip(flat, drawers)):
        drawer(ax)
        setup_size_axis(ax, study.sizes, bottom_row=index // ncols == nrows - 1)
    for ax in flat[count:]:
        ax.remove()

    note = unsolved_note(study)
    if note:
        fig.text(0.5, 0.0, note, ha="center", va="top", fontsize=7.5, color="#555555",
                 wrap=True)

    pad = header_pad(fig)
    top = add_title(fig, title, 11, 1.0, pad)  # the title and legends sit above the panels
    weights, styles = legend_groups(study, colours)
    kinds = len(set(weight_kind(w) for w in study.weights))
    for handles, widest in ((weights, kinds), (styles, len(styles))):
        # As few rows as fit the width.
        top = add_legend(fig, handles, top, range(widest, 0, -1), handlelength=2.2,
                         columnspacing=1.4, borderaxespad=0.0, borderpad=0.2)
    fit_panels_below(fig, axes[0], top - pad)
    return fig
