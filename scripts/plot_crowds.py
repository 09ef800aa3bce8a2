#!/usr/bin/python3
"""Plot a crowd study: privacy exposure as a crowd grows, and the error of an occlusion-free camera.

A crowd study (`privmap run` with a crowd experiment) plans the same queries among crowds of
1, 2, 4, ... people (several random crowds per size) for several privacy weights, once on labels
computed with occlusion (people hide each other from the camera) and once without. The figure has
one row of panels (or a 2x2 grid with --layout grid), all over the crowd size on a log2 axis:

  (a) the violation fraction of the paths planned with occlusion, as the occlusion-aware camera
      sees them (the truth);
  (b) the length of the same paths;
  (c) the overestimate of the occlusion-free model for the same paths (its violation fraction
      minus the true one);
  (d) the share of the whole roadmap's length that violates, with occlusion on and off
      (instances.csv; the panel is left out when the file is absent).

In (a)-(c) each privacy weight is a line through the median over all (crowd seed, query) pairs
of a size, with a band over the interquartile range and a marker at every size; (c) adds the
mean as a dashed line. (d) shows the median and interquartile range over the crowd seeds.
Weights are coloured by kind as in plot_sweep.py (agnostic grey, preserving blue, violating
vermillion); several weights of one kind get lighter (small |w|) to darker (large |w|) shades.
Unsolved rows are left out; a size where a weight solved nothing leaves a gap in its line (a
size cut off on both sides shows its interquartile range as a bar), and a footnote gives
solved/total wherever some queries failed.

Input: STUDY_DIR, a crowd study folder written by `privmap run`:

  runs.csv       one row per (crowd instance, query, weight, planner; a repeated key is an
                 error, |w| >= 1 as in plot_sweep.py); the columns read are
                 `crowd_size`, `crowd_seed`, `query`, `weight`, `planner` ("occlusion" or
                 "no_occlusion"; only "occlusion" rows are plotted), `solved` (0/1; empty counts
                 as unsolved), `violation_fraction`, `length` and `overestimate`. Other columns
                 are ignored.
  instances.csv  optional; one row per crowd instance: `crowd_size`, `crowd_seed`,
                 `violating_length_fraction` and `violating_length_fraction_unoccluded`.
  manifest.json  optional; `title`, else `study`, `scene` and `group`, name the figure.

Output: OUT_PREFIX.png and OUT_PREFIX.pdf, written to temporary files in the same folder and
renamed into place once both are complete. With --table a markdown table (one row per crowd
size; per weight the median violation fraction, the median overestimate and solved/total of the
occlusion-planned paths) is printed to stdout; -o is then optional.

Usage:
    scripts/plot_crowds.py STUDY_DIR -o OUT_PREFIX [--title TITLE] [--layout row|grid] [--table]

Errors (a missing folder, file or column, a value that is not a number, no rows) are reported as
one line on stderr and exit with status 1, leaving no output behind.
"""

from __future__ import annotations

import argparse
import math
import os
import sys
from dataclasses import dataclass
from pathlib import Path

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))

# Weight kinds, colours, the manifest and the atomic PNG+PDF writer are shared with the sweep
# figure (the plotting package beside this script), so both classify, colour and write the same
# way. Importing the package also selects the Agg backend.
from plotting.errors import PlotError as SweepError  # noqa: E402
from plotting.io import manifest_title, output_prefix, read_manifest, save_figure  # noqa: E402
from plotting.tables import format_value  # noqa: E402
from plotting.weights import (AGNOSTIC, KIND_COLOURS, PRESERVING, VIOLATING,  # noqa: E402
                              WEIGHT_TOLERANCE, format_weight, ordered_weights, weight_kind)

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from matplotlib.colors import to_hex, to_rgb  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402
from matplotlib.ticker import FixedLocator, NullLocator  # noqa: E402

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

PANEL_WIDTH_IN = 3.3
PANEL_HEIGHT_IN = 2.7
HEADER_PAD_IN = 0.05
BAND_ALPHA = 0.2
LINE_WIDTH = 1.6
MEAN_LINE_WIDTH = 1.1
MARKER_SIZE = 4.5
KIND_MARKERS = {AGNOSTIC: "o", PRESERVING: "s", VIOLATING: "^"}
KIND_NAMES = {AGNOSTIC: "agnostic", PRESERVING: "preserving", VIOLATING: "violating"}
SHADE_RANGE = (-0.45, 0.35)  # lighten the smallest |w| of a kind, darken the largest
ROADMAP_SERIES = (  # (instances.csv column, legend label, colour, marker)
    ("violating_length_fraction", "occlusion-aware camera", "#222222", "o"),
    ("violating_length_fraction_unoccluded", "occlusion-free model", "#cc79a7", "D"),
)


class CrowdError(SweepError):
    """A problem with the input or output that ends the run with a one-line message."""


@dataclass
class CrowdStudy:
    """One crowd study folder: the occlusion-planned runs, the instances and a title."""

    folder: Path
    title: str
    runs: pd.DataFrame             # planner == "occlusion" only
    instances: pd.DataFrame | None
    sizes: list[int]
    weights: list[float]


# ----------------------------------------------------------------------------------------------
# Input.


def read_table(path: Path, columns: tuple[str, ...], numeric: tuple[str, ...],
               integer: tuple[str, ...]) -> pd.DataFrame:
    """Load a CSV, check that the named columns exist and hold finite numbers (integers where
    asked), and return it with a `line` column giving each row's line in the file."""
    if not path.is_file():
        raise CrowdError(f"missing file: {path}")
    try:
        # Blank lines are kept (as empty rows, dropped below) so that row i is line i + 2.
        table = pd.read_csv(path, skip_blank_lines=False, dtype=str, keep_default_na=False)
    except (OSError, ValueError, pd.errors.ParserError) as error:
        raise CrowdError(f"{path}: cannot read CSV: {error}") from error
    missing = [column for column in columns if column not in table.columns]
    if missing:
        raise CrowdError(f"{path}: missing column(s): {', '.join(missing)}")
    table = table.fillna("").apply(lambda column: column.str.strip())
    table["line"] = np.arange(len(table)) + 2
    table = table[(table.drop(columns="line") != "").any(axis=1)].copy()
    if table.empty:
        raise CrowdError(f"{path}: no rows")
    for column in numeric:
        text = table[column]
        numbers = pd.to_numeric(text.where(text != ""), errors="coerce")
        bad = (numbers.isna() & (text != "")) | np.isinf(numbers)
        if column in integer:
            bad |= numbers.isna() | (numbers.notna() & (numbers != np.round(numbers)))
        if bad.any():
            row = table[bad].iloc[0]
            what = "an integer" if column in integer else "a finite number"
            raise CrowdError(f"{path}:{row['line']}: column {column}: "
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
        raise CrowdError(f"{path}:{lines}: duplicate rows for {described}")


def check_sizes(table: pd.DataFrame, path: Path) -> None:
    """Crowd sizes must be >= 0 (0 is drawn on a linear stretch of the axis)."""
    negative = table[table["crowd_size"] < 0]
    if not negative.empty:
        row = negative.iloc[0]
        raise CrowdError(f"{path}:{row['line']}: column crowd_size: {row['crowd_size']} < 0")


def read_runs(folder: Path) -> pd.DataFrame:
    """runs.csv, checked, restricted to the paths planned with occlusion."""
    path = folder / RUNS_FILE
    runs = read_table(path, RUN_COLUMNS, RUN_NUMERIC, RUN_INTEGER)
    empty_weight = runs[runs["weight"].isna()]
    if not empty_weight.empty:
        raise CrowdError(f"{path}:{empty_weight['line'].iloc[0]}: column weight: empty")
    small = runs[runs["weight"].abs() < 1.0 - WEIGHT_TOLERANCE]
    if not small.empty:
        row = small.iloc[0]
        raise CrowdError(f"{path}:{row['line']}: column weight: {row['weight']:g} has |w| < 1")
    bad_solved = runs[runs["solved"].notna() & ~runs["solved"].isin([0, 1])]
    if not bad_solved.empty:
        row = bad_solved.iloc[0]
        raise CrowdError(f"{path}:{row['line']}: column solved: '{row['solved']:g}' is not 0/1")
    check_sizes(runs, path)
    check_unique(runs, RUN_KEY, path)
    runs["solved"] = runs["solved"].fillna(0).astype(bool)
    occlusion = runs[runs["planner"] == OCCLUSION_PLANNER].copy()
    if occlusion.empty:
        found = ", ".join(sorted(set(runs["planner"]))) or "none"
        raise CrowdError(f"{path}: no rows with planner '{OCCLUSION_PLANNER}' "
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
        raise CrowdError(f"no such crowd study folder: {path}")
    runs = read_runs(path)
    instances = read_instances(path)
    title = study_title(read_manifest(path)) or path.resolve().name
    sizes = set(int(size) for size in runs["crowd_size"])
    if instances is not None:
        sizes |= set(int(size) for size in instances["crowd_size"])
    return CrowdStudy(folder=path, title=title, runs=runs, instances=instances,
                      sizes=sorted(sizes), weights=ordered_weights(runs["weight"]))


# ----------------------------------------------------------------------------------------------
# Statistics.


@dataclass
class Curve:
    """Per crowd size: median, quartiles and mean (NaN where there is no value)."""

    sizes: np.ndarray
    median: np.ndarray
    low: np.ndarray
    high: np.ndarray
    mean: np.ndarray


def summarise(table: pd.DataFrame, column: str, sizes: list[int]) -> Curve:
    """Median, interquartile range and mean of a column's finite values at every crowd size."""
    stats = np.full((4, len(sizes)), np.nan)
    for i, size in enumerate(sizes):
        values = table.loc[table["crowd_size"] == size, column].to_numpy(dtype=float)
        values = values[np.isfinite(values)]
        if values.size:
            stats[0, i] = np.median(values)
            stats[1, i], stats[2, i] = np.percentile(values, [25, 75])
            stats[3, i] = values.mean()
    return Curve(np.asarray(sizes, dtype=float), *stats)


def solved_runs(study: CrowdStudy, weight: float) -> pd.DataFrame:
    """The solved occlusion-planned rows of one weight."""
    runs = study.runs
    return runs[(runs["weight"] == weight) & runs["solved"]]


# ----------------------------------------------------------------------------------------------
# Colours.


def shade(colour: str, amount: float) -> str:
    """A colour lightened towards white (amount < 0) or darkened towards black (amount > 0)."""
    rgb = np.array(to_rgb(colour))
    target = np.zeros(3) if amount > 0 else np.ones(3)
    return to_hex(rgb + abs(amount) * (target - rgb))


def weight_colours(weights: list[float]) -> dict[float, str]:
    """A colour per weight: its kind's colour, in shades when a kind has several weights."""
    colours = {}
    for kind in (AGNOSTIC, PRESERVING, VIOLATING):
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
    return f"w = {format_weight(weight)} ({KIND_NAMES[weight_kind(weight)]})"


# ----------------------------------------------------------------------------------------------
# Figure.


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
    ax.set_xticklabels([str(size) for size in sizes], fontsize=8.5)
    ax.tick_params(axis="y", labelsize=8.5)
    ax.grid(color="#e3e3e3", linewidth=0.6, zorder=0)
    ax.set_axisbelow(True)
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
    for kind in (AGNOSTIC, PRESERVING, VIOLATING):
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

    renderer = fig.canvas.get_renderer()
    pad = HEADER_PAD_IN / fig.get_figheight()
    top = 1.0  # figure fraction below which the panels go; the title and legends sit above
    if title:
        heading = fig.suptitle(title, fontsize=11, y=top, va="top")
        top = heading.get_window_extent(renderer).y0 / fig.bbox.height - pad
    weights, styles = legend_groups(study, colours)
    kinds = len(set(weight_kind(w) for w in study.weights))
    for handles, widest in ((weights, kinds), (styles, len(styles))):
        for legend_columns in range(widest, 0, -1):  # as few rows as fit the width
            legend = fig.legend(handles=handles, loc="upper center", ncol=legend_columns,
                                fontsize=8.5, frameon=False, bbox_to_anchor=(0.5, top),
                                handlelength=2.2, columnspacing=1.4, borderaxespad=0.0,
                                borderpad=0.2)
            extent = legend.get_window_extent(renderer)
            if extent.width <= fig.bbox.width or legend_columns == 1:
                break
            legend.remove()
        top = extent.y0 / fig.bbox.height
    top -= pad
    fig.tight_layout(rect=(0.0, 0.0, 1.0, top), h_pad=1.2, w_pad=1.0)
    # tight_layout leaves a margin under the rect; close it so the panel titles sit just below
    # the legend.
    overhang = max(ax.get_tightbbox(renderer).y1 - ax.get_window_extent(renderer).y1
                   for ax in axes[0] if ax.figure is fig)
    fig.subplots_adjust(top=top - overhang / fig.bbox.height)
    return fig


# ----------------------------------------------------------------------------------------------
# Table.


def crowd_table(study: CrowdStudy) -> str:
    """A markdown table: per crowd size and weight the median violation fraction and median
    overestimate of the solved occlusion-planned paths, and solved/total."""
    header = ["people"]
    for weight in study.weights:
        name = f"w={weight:g}"
        header += [f"{name} violation (median)", f"{name} overestimate (median)",
                   f"{name} solved"]
    lines = [
        f"### {study.title}",
        "",
        "Paths planned with occlusion; the violation fraction is the occlusion-aware camera's, "
        "the overestimate is the occlusion-free model's minus it.",
        "",
        "| " + " | ".join(header) + " |",
        "| " + " | ".join("---:" for _ in header) + " |",
    ]
    runs = study.runs
    for size in study.sizes:
        cells = [str(size)]
        for weight in study.weights:
            rows = runs[(runs["crowd_size"] == size) & (runs["weight"] == weight)]
            solved = rows[rows["solved"]]
            for column in ("violation_fraction", "overestimate"):
                values = solved[column].to_numpy(dtype=float)
                values = values[np.isfinite(values)]
                cells.append(format_value(float(np.median(values))) if values.size else "–")
            cells.append(f"{len(solved)}/{len(rows)}")
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


# ----------------------------------------------------------------------------------------------
# Command line.


def parse_args(argv: list[str]) -> argparse.Namespace:
    """The command line; -o is required unless --table is given."""
    parser = argparse.ArgumentParser(
        description="Crowd study figure: violation fraction, path length and the occlusion-free "
                    "model's overestimate over the crowd size, per privacy weight.")
    parser.add_argument("folder", metavar="STUDY_DIR",
                        help="crowd study folder of `privmap run` (runs.csv, instances.csv, "
                             "manifest.json)")
    parser.add_argument("-o", "--output", metavar="OUT_PREFIX",
                        help="write OUT_PREFIX.png and OUT_PREFIX.pdf")
    parser.add_argument("--title", help="figure and table title (default: from manifest.json, "
                                        "else the folder name)")
    parser.add_argument("--layout", choices=("row", "grid"), default="row",
                        help="one row of panels (default) or a 2x2 grid")
    parser.add_argument("--table", action="store_true",
                        help="print a markdown table per crowd size to stdout")
    args = parser.parse_args(argv)
    if args.output is None and not args.table:
        parser.error("nothing to do: give -o OUT_PREFIX and/or --table")
    return args


def main(argv: list[str] | None = None) -> int:
    """Load the study, then write the figure and/or print the table."""
    args = parse_args(sys.argv[1:] if argv is None else argv)
    try:
        study = load_study(args.folder)
        if args.title:
            study.title = args.title
        table = crowd_table(study) if args.table else None
        prefix = output_prefix(args.output) if args.output else None
        if prefix is not None:
            with plt.rc_context({"pdf.fonttype": 42, "ps.fonttype": 42,
                                 "font.family": "DejaVu Sans"}):
                fig = build_figure(study, study.title, args.layout)
                try:
                    save_figure(fig, prefix)
                finally:
                    plt.close(fig)
        if table is not None:
            print(table, flush=True)
    except BrokenPipeError:
        # The reader of the table went away (e.g. `| head`); not an error of ours.
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0
    except SweepError as error:
        print(f"plot_crowds.py: error: {error}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
