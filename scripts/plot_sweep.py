#!/usr/bin/python3
"""Plot privacy-weight sweeps as violin plots, as in Fig. 2 of the paper.

For every sweep folder (a "study", e.g. one scene and planning group) the figure has one column
of two panels over the privacy weights:

  * top: the violation fraction of the solved paths (sum V / sum L along the path, 0..1);
  * bottom: the path length (sum L, in the roadmap's metric).

Each weight gets a violin (kernel density of the solved queries), a marker at the mean and a line
at the median; the mean is printed above the violin. The weights are ordered as in the paper:
the agnostic weight (1, then -1) first, then the privacy-preserving weights (w > 1) ascending,
then the privacy-violating ones (w < -1) by growing magnitude (-2, -5, -10); the three kinds are
coloured consistently (agnostic grey, preserving blue, violating vermillion). A weight without a
single solved query is marked "no path"; a weight whose values are all equal (no density to
draw) gets a flat bar instead of a violin. When some queries of a weight were not solved, the
bottom tick label shows solved/total.

Input: each SWEEP_DIR is the output of `privmap sweep ... -o DIR`:

  runs.csv       one row per (query, weight); the columns read here are `query`, `weight`,
                 `solved` (0/1), `violation_fraction` and `length` (empty when unsolved) and,
                 for --table, `length_ratio` (length / agnostic length of the same query, empty
                 when either path is missing). Other columns (violation, exposure,
                 path_vertices, search_seconds, seen:<region>, ...) are ignored.
  manifest.json  optional; `scene` (a name, or a scene file shown by its stem), `group` and
                 `inputs.labels.{model, occlusion}` name the column (e.g. "manipulation_3 ·
                 arm_torso · rays, occlusion on"); --labels overrides it, and without it the
                 folder name is used.

summary.json is not read: everything is computed from runs.csv, so the figure and the table
always agree with the raw runs.

Output: OUT_PREFIX.png and OUT_PREFIX.pdf, each written to a temporary file in the same folder
and renamed into place only once both are complete. With --table, one markdown table per study
(weight, mean violation fraction, mean length, mean length ratio, solved/total) is printed to
stdout; -o is then optional.

Usage:
    scripts/plot_sweep.py SWEEP_DIR [SWEEP_DIR ...] -o OUT_PREFIX [--title TITLE]
                          [--labels NAME ...] [--table]

Errors (a missing folder or file, a missing column, bad numbers) are reported as one line on
stderr and exit with status 1, leaving no output behind.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402
from matplotlib.transforms import blended_transform_factory  # noqa: E402

RUNS_FILE = "runs.csv"
MANIFEST_FILE = "manifest.json"
REQUIRED_COLUMNS = ("query", "weight", "solved", "violation_fraction", "length")
TABLE_COLUMNS = ("length_ratio",)
NUMERIC_COLUMNS = ("weight", "solved", "violation_fraction", "length", "length_ratio")

AGNOSTIC, PRESERVING, VIOLATING = "agnostic", "preserving", "violating"
KIND_COLOURS = {AGNOSTIC: "#8c8c8c", PRESERVING: "#0072b2", VIOLATING: "#d55e00"}
KIND_TEXT_COLOURS = {AGNOSTIC: "#505050", PRESERVING: "#0072b2", VIOLATING: "#d55e00"}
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
HEADER_PAD_IN = 0.05    # gap below the title and below the legend
VIOLIN_WIDTH = 0.8      # in x-slot units (one slot per weight)
MEDIAN_HALF_WIDTH = 0.2
FLAT_HALF_WIDTH = 0.3
DATA_TOP_FRACTION = 0.86  # data occupies the lower part of a panel; the means sit above it
MEAN_TEXT_Y = 0.95        # axes fraction of the printed means
MEAN_FONT_SIZE = 8
WEIGHT_TOLERANCE = 1e-9


class SweepError(Exception):
    """A problem with the input or output that ends the run with a one-line message."""


@dataclass
class Study:
    """One sweep folder: its runs and the title of its figure column."""

    folder: Path
    title: str
    runs: pd.DataFrame
    weights: list[float] = field(default_factory=list)


# ----------------------------------------------------------------------------------------------
# Weights.


def weight_kind(weight: float) -> str:
    """Classify a privacy weight: agnostic (|w| = 1), preserving (w > 1) or violating (w < -1)."""
    if abs(abs(weight) - 1.0) <= WEIGHT_TOLERANCE:
        return AGNOSTIC
    return PRESERVING if weight > 0 else VIOLATING


def weight_order_key(weight: float) -> tuple[int, float]:
    """Sort key for the paper's order: 1, -1, then w > 1 ascending, then w < -1 descending."""
    kind = weight_kind(weight)
    if kind == AGNOSTIC:
        return (0, -weight)          # 1 before -1
    if kind == PRESERVING:
        return (1, weight)           # 2, 5, 10
    return (2, -weight)              # -2, -5, -10


def ordered_weights(weights) -> list[float]:
    """The distinct weights of a sweep, in the paper's order."""
    return sorted(set(float(w) for w in weights), key=weight_order_key)


def format_weight(weight: float) -> str:
    """A weight as a short tick label ("1", "-10", "2.5"), with a true minus sign."""
    return f"{weight:g}".replace("-", "−")


def format_value(value: float) -> str:
    """A mean to 3 significant digits for the tables ("0.12", "0.00312", "12.3"); a dash when
    undefined."""
    if value is None or not math.isfinite(value):
        return "–"
    return f"{value:.3g}"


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


# ----------------------------------------------------------------------------------------------
# Input.


def read_manifest(folder: Path) -> dict:
    """The folder's manifest.json as a dict; an empty dict when the file is absent."""
    path = folder / MANIFEST_FILE
    if not path.is_file():
        return {}
    try:
        with path.open(encoding="utf-8") as handle:
            manifest = json.load(handle)
    except (OSError, ValueError) as error:
        raise SweepError(f"{path}: cannot read JSON: {error}") from error
    return manifest if isinstance(manifest, dict) else {}


def manifest_title(manifest: dict) -> str | None:
    """A column title from the manifest, e.g. "manipulation_3 · arm_torso · rays, occlusion on".

    Every field is optional; None when the manifest names nothing.
    """
    parts = []
    scene = manifest.get("scene")
    if isinstance(scene, str) and scene:
        # A scene file path ("scenes/manipulation_3.yaml") is shown by its stem.
        is_file = scene.lower().endswith((".yaml", ".yml"))
        parts.append(Path(scene).stem if is_file else scene)
    if manifest.get("group"):
        parts.append(str(manifest["group"]))
    # privmap sweep records the label settings under inputs.labels.
    inputs = manifest.get("inputs")
    labels = inputs.get("labels") if isinstance(inputs, dict) else manifest.get("labels")
    if isinstance(labels, dict) and labels.get("model"):
        model = str(labels["model"])
        occlusion = labels.get("occlusion")
        if model == "rays" and occlusion is not None:
            if isinstance(occlusion, str):
                on = occlusion.strip().lower() in ("on", "true", "1", "yes")
            else:
                on = bool(occlusion)
            model += ", occlusion " + ("on" if on else "off")
        parts.append(model)
    return " · ".join(parts) if parts else None


def read_runs(folder: Path, need_table: bool) -> pd.DataFrame:
    """Load and check runs.csv: required columns present, numbers numeric, |w| >= 1."""
    path = folder / RUNS_FILE
    if not path.is_file():
        raise SweepError(f"missing file: {path}")
    try:
        runs = pd.read_csv(path)
    except (OSError, ValueError, pd.errors.ParserError) as error:
        raise SweepError(f"{path}: cannot read CSV: {error}") from error
    required = REQUIRED_COLUMNS + (TABLE_COLUMNS if need_table else ())
    missing = [column for column in required if column not in runs.columns]
    if missing:
        raise SweepError(f"{path}: missing column(s): {', '.join(missing)}")
    if runs.empty:
        raise SweepError(f"{path}: no rows")
    for column in NUMERIC_COLUMNS:
        if column in runs.columns:
            numbers = pd.to_numeric(runs[column], errors="coerce")
            bad = numbers.isna() & runs[column].notna()
            if bad.any():
                row = int(np.flatnonzero(bad.to_numpy())[0])
                raise SweepError(f"{path}:{row + 2}: column {column}: "
                                 f"'{runs[column].iloc[row]}' is not a number")
            runs[column] = numbers
    if runs["weight"].isna().any():
        raise SweepError(f"{path}: empty weight in {int(runs['weight'].isna().sum())} row(s)")
    small = runs.loc[runs["weight"].abs() < 1.0 - WEIGHT_TOLERANCE, "weight"]
    if not small.empty:
        raise SweepError(f"{path}: weight {small.iloc[0]:g} has |w| < 1")
    runs["solved"] = runs["solved"].fillna(0).astype(bool)
    return runs


def load_study(folder: str, label: str | None, need_table: bool) -> Study:
    """Read one sweep folder into a Study, titled by label, the manifest or the folder name."""
    path = Path(folder)
    if not path.is_dir():
        raise SweepError(f"no such sweep folder: {path}")
    runs = read_runs(path, need_table)
    title = label or manifest_title(read_manifest(path)) or path.resolve().name
    return Study(folder=path, title=title, runs=runs, weights=ordered_weights(runs["weight"]))


def solved_values(runs: pd.DataFrame, weight: float, column: str) -> np.ndarray:
    """The finite values of a column over the solved rows of one weight."""
    rows = runs[(runs["weight"] == weight) & runs["solved"]]
    values = rows[column].to_numpy(dtype=float)
    return values[np.isfinite(values)]


def solved_counts(runs: pd.DataFrame, weight: float) -> tuple[int, int]:
    """(solved queries, all queries) of one weight."""
    rows = runs[runs["weight"] == weight]
    return int(rows["solved"].sum()), len(rows)


# ----------------------------------------------------------------------------------------------
# Table.


def study_table(study: Study) -> str:
    """A markdown table of one study: per weight the means over solved queries and solved/total."""
    lines = [
        f"### {study.title}",
        "",
        "| weight | violation fraction (mean) | length (mean) | length ratio (mean) | solved |",
        "| ---: | ---: | ---: | ---: | ---: |",
    ]
    for weight in study.weights:
        cells = []
        for column in ("violation_fraction", "length", "length_ratio"):
            values = solved_values(study.runs, weight, column)
            cells.append(format_value(float(values.mean())) if values.size else "–")
        solved, total = solved_counts(study.runs, weight)
        cells.append(f"{solved}/{total}")
        lines.append(f"| {weight:g} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


# ----------------------------------------------------------------------------------------------
# Figure.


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


def draw_panel(ax, study: Study, column: str, ylabel: str | None, bottom_row: bool) -> None:
    """One panel: all weights of a study for one metric, with the means printed on top."""
    text_transform = blended_transform_factory(ax.transData, ax.transAxes)
    low, high = math.inf, -math.inf
    for x, weight in enumerate(study.weights):
        values = solved_values(study.runs, weight, column)
        kind = weight_kind(weight)
        colour = KIND_COLOURS[kind]
        if values.size == 0:
            ax.text(x, 0.45, "no path", transform=text_transform, rotation=90, ha="center",
                    va="center", fontsize=8, style="italic", color="#555555")
            mean_text = "–"
        else:
            draw_distribution(ax, x, values, colour)
            low, high = min(low, float(values.min())), max(high, float(values.max()))
            mean_text = format_mean_label(float(values.mean()))
        ax.text(x, MEAN_TEXT_Y, mean_text, transform=text_transform, ha="center", va="center",
                fontsize=MEAN_FONT_SIZE,
                color=KIND_TEXT_COLOURS[kind] if values.size else "#555555")
    set_value_limits(ax, column, low, high)

    ax.set_xlim(-0.6, len(study.weights) - 0.4)
    ax.set_xticks(range(len(study.weights)))
    tick_labels = []
    for weight in study.weights:
        label = format_weight(weight)
        solved, total = solved_counts(study.runs, weight)
        if bottom_row and solved < total:
            label += f"\n{solved}/{total}"
        tick_labels.append(label)
    ax.set_xticklabels(tick_labels, fontsize=8.5)
    for tick, weight in zip(ax.get_xticklabels(), study.weights):
        tick.set_color(KIND_TEXT_COLOURS[weight_kind(weight)])
    ax.tick_params(axis="y", labelsize=8.5)
    ax.grid(axis="y", color="#e3e3e3", linewidth=0.6, zorder=0)
    ax.set_axisbelow(True)
    if bottom_row:
        ax.set_xlabel("privacy weight w", fontsize=9)
    if ylabel:
        ax.set_ylabel(ylabel, fontsize=9.5)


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

    kinds = [AGNOSTIC, PRESERVING, VIOLATING]
    handles = [Patch(facecolor=KIND_COLOURS[k], edgecolor=KIND_COLOURS[k], alpha=0.55,
                     label=KIND_LEGEND[k]) for k in kinds]
    handles.append(Line2D([], [], marker="o", markersize=5, markerfacecolor="white",
                          markeredgecolor="black", linestyle="none", label="mean (printed above)"))
    handles.append(Line2D([], [], color="black", linewidth=1.2, label="median"))
    renderer = fig.canvas.get_renderer()
    pad = HEADER_PAD_IN / fig.get_figheight()
    top = 1.0  # figure fraction below which the panels go; the title and legend sit above
    if title:
        heading = fig.suptitle(title, fontsize=12, y=top, va="top")
        top = heading.get_window_extent(renderer).y0 / fig.bbox.height - pad
    for legend_columns in (len(handles), 3, 2, 1):  # as few rows as fit the figure's width
        legend = fig.legend(handles=handles, loc="upper center", ncol=legend_columns,
                            fontsize=8.5, frameon=False, bbox_to_anchor=(0.5, top))
        extent = legend.get_window_extent(renderer)
        if extent.width <= fig.bbox.width or legend_columns == 1:
            break
        legend.remove()
    top = extent.y0 / fig.bbox.height - pad
    fig.tight_layout(rect=(0.0, 0.0, 1.0, top), h_pad=1.2, w_pad=1.0)
    # tight_layout leaves a generous margin under the rect; close it so that the column titles
    # sit just below the legend.
    overhang = max(ax.get_tightbbox(renderer).y1 - ax.get_window_extent(renderer).y1
                   for ax in axes[0])
    fig.subplots_adjust(top=top - overhang / fig.bbox.height)
    fig.align_xlabels(axes[-1])
    return fig


def default_file_mode() -> int:
    """The mode an ordinary new file gets under the current umask (mkstemp creates 0600)."""
    umask = os.umask(0)
    os.umask(umask)
    return 0o666 & ~umask


def save_figure(fig, prefix: Path) -> list[Path]:
    """Write PREFIX.png and PREFIX.pdf atomically: both go to temporary files in the target
    folder first and are renamed only once both are complete."""
    folder = prefix.parent
    targets = [prefix.with_name(prefix.name + ext) for ext in (".png", ".pdf")]
    temporaries: list[Path] = []
    mode = default_file_mode()
    try:
        folder.mkdir(parents=True, exist_ok=True)
        for target in targets:
            handle, name = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=folder)
            temporaries.append(Path(name))
            os.chmod(name, mode)
            with os.fdopen(handle, "wb") as stream:
                fig.savefig(stream, format=target.suffix[1:], dpi=200, bbox_inches="tight",
                            metadata=None)
                stream.flush()
                os.fsync(stream.fileno())
        for temporary, target in zip(temporaries, targets):
            os.replace(temporary, target)
    except OSError as error:
        raise SweepError(f"cannot write {prefix}.png/.pdf: {error}") from error
    finally:
        for temporary in temporaries:
            if temporary.exists():
                temporary.unlink()
    return targets


# ----------------------------------------------------------------------------------------------
# Command line.


def parse_args(argv: list[str]) -> argparse.Namespace:
    """The command line; -o is required unless --table is given."""
    parser = argparse.ArgumentParser(
        description="Violin plots of privacy-weight sweeps (paper Fig. 2): violation fraction "
                    "and path length per privacy weight, one column per sweep folder.")
    parser.add_argument("folders", nargs="+", metavar="SWEEP_DIR",
                        help="output folder of `privmap sweep` (runs.csv, manifest.json)")
    parser.add_argument("-o", "--output", metavar="OUT_PREFIX",
                        help="write OUT_PREFIX.png and OUT_PREFIX.pdf")
    parser.add_argument("--title", help="figure title (default: none)")
    parser.add_argument("--labels", nargs="+", metavar="NAME",
                        help="column titles, one per SWEEP_DIR (default: from manifest.json)")
    parser.add_argument("--table", action="store_true",
                        help="print a markdown table per study to stdout")
    args = parser.parse_args(argv)
    if args.output is None and not args.table:
        parser.error("nothing to do: give -o OUT_PREFIX and/or --table")
    if args.labels is not None and len(args.labels) != len(args.folders):
        parser.error(f"--labels: {len(args.labels)} name(s) for {len(args.folders)} folder(s)")
    return args


def output_prefix(text: str) -> Path:
    """OUT_PREFIX as a path; a trailing .png or .pdf is dropped (both files are written)."""
    prefix = Path(text)
    if prefix.suffix.lower() in (".png", ".pdf"):
        prefix = prefix.with_suffix("")
    if not prefix.name:
        raise SweepError(f"-o {text}: not a file prefix")
    return prefix


def main(argv: list[str] | None = None) -> int:
    """Load the studies, then print the tables and/or write the figure."""
    args = parse_args(sys.argv[1:] if argv is None else argv)
    try:
        labels = args.labels or [None] * len(args.folders)
        studies = [load_study(folder, label, args.table)
                   for folder, label in zip(args.folders, labels)]
        prefix = output_prefix(args.output) if args.output else None
        if prefix is not None:
            with plt.rc_context({"pdf.fonttype": 42, "ps.fonttype": 42,
                                 "font.family": "DejaVu Sans"}):
                fig = build_figure(studies, args.title)
                try:
                    save_figure(fig, prefix)
                finally:
                    plt.close(fig)
        if args.table:
            print("\n\n".join(study_table(study) for study in studies))
    except SweepError as error:
        print(f"plot_sweep.py: error: {error}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
