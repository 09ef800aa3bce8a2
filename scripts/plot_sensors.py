#!/usr/bin/python3
"""Plot a cameras-and-targets study (docs/cameras.md): what several cameras see, and what a
double agent targeting one person gets.

Two panels from the study folder's summary.json:

  * left: at each weight, the mean violation fraction of the paths planned through every
    camera together, measured through each camera alone and through all of them (bars, with
    95% intervals): how much more a second camera sees on the same paths;
  * right: at w = -5 (or the study's first violating weight), per person and through each
    camera alone, the fraction of the path that sees that person for a double agent seeking
    that person alone, the others ignored (solid), against the untargeted double agent of the
    same weight through the same camera (hatched).

Output: OUT_PREFIX.png and OUT_PREFIX.pdf, written atomically. Errors (a missing folder or
file, a summary without the study's fields) are one line on stderr and exit status 1, leaving
no output behind.

Usage:
    scripts/plot_sensors.py STUDY_DIR -o OUT_PREFIX [--title TITLE]
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))

import numpy as np  # noqa: E402

from plotting.cli import add_output_option, run  # noqa: E402
from plotting.errors import PlotError  # noqa: E402
from plotting.io import output_prefix, read_json, write_figure  # noqa: E402

VIEW_COLOURS = ["#0072B2", "#E69F00", "#009E73", "#CC79A7", "#56B4E9"]


def parse_args(argv: list[str]) -> argparse.Namespace:
    parser = argparse.ArgumentParser(
        description="Bars of what each camera sees and what a targeted double agent captures.")
    parser.add_argument("folder", metavar="STUDY_DIR",
                        help="a cameras-and-targets study folder (summary.json)")
    parser.add_argument("--title", help="the figure's title")
    add_output_option(parser)
    args = parser.parse_args(argv)
    if args.output is None:
        parser.error("-o OUT_PREFIX is required")
    return args


def load_summary(folder: Path) -> dict:
    """The study's summary.json, checked for the fields the figure reads."""
    summary = read_json(folder / "summary.json")
    for field in ("views", "people", "camera_views", "targets"):
        if field not in summary:
            raise PlotError(f"{folder / 'summary.json'}: {field}: missing "
                            "(is this a cameras-and-targets study folder?)")
    return summary


def mean_and_error(entry) -> tuple[float, list[float]]:
    """The mean and its interval's distances below and above (NaN when missing)."""
    if not isinstance(entry, dict) or entry.get("mean") is None:
        return float("nan"), [0.0, 0.0]
    mean = float(entry["mean"])
    ci = entry.get("mean_ci95") or [mean, mean]
    return mean, [max(mean - float(ci[0]), 0.0), max(float(ci[1]) - mean, 0.0)]


def draw_cameras(ax, summary: dict) -> None:
    views = summary["views"]
    every = views[-1]
    rows = [r for r in summary["camera_views"] if r["plan"] == every]
    x = np.arange(len(rows))
    width = 0.8 / len(views)
    for k, view in enumerate(views):
        means, errors = zip(*(mean_and_error(r["seen_by"].get(view)) for r in rows))
        ax.bar(x + (k - (len(views) - 1) / 2) * width, np.array(means) * 100, width,
               yerr=np.array(errors).T * 100, capsize=2, label=f"seen by {view}",
               color=VIEW_COLOURS[k % len(VIEW_COLOURS)])
    ax.set_xticks(x, [f"{r['weight']:g}" for r in rows])
    ax.set_xlabel("privacy weight w (planned through every camera)")
    ax.set_ylabel("violation fraction (%)")
    ax.set_title("What each camera sees on the same paths")
    ax.legend(fontsize=8)


def target_weight(summary: dict) -> float | None:
    """The violating weight the right panel shows: -5 when the study has it, else its first."""
    weights = sorted({r["weight"] for r in summary["targets"]}, key=abs)
    if not weights:
        return None
    return -5.0 if -5.0 in weights else weights[0]


def draw_targets(ax, summary: dict) -> None:
    weight = target_weight(summary)
    if weight is None:
        ax.text(0.5, 0.5, "no violating weight in the study", ha="center", va="center")
        ax.set_axis_off()
        return
    people = summary["people"]
    views = summary["views"][:-1]  # each camera alone: the view where planning matters
    x = np.arange(len(people))
    width = 0.8 / (2 * len(views))
    for k, view in enumerate(views):
        colour = VIEW_COLOURS[k % len(VIEW_COLOURS)]
        for j, (field, hatch, label) in enumerate(
                (("target_fraction", None, f"{view}: targeted"),
                 ("untargeted_target_fraction", "//", f"{view}: untargeted"))):
            rows = [next(r for r in summary["targets"]
                         if r["weight"] == weight and r["view"] == view and r["person"] == p
                         and r["others"] == "ignored") for p in people]
            means, errors = zip(*(mean_and_error(r[field]) for r in rows))
            offset = (2 * k + j - (2 * len(views) - 1) / 2) * width
            ax.bar(x + offset, np.array(means) * 100, width, yerr=np.array(errors).T * 100,
                   capsize=2, color=colour, hatch=hatch, edgecolor="white",
                   alpha=1.0 if hatch is None else 0.55, label=label)
    ax.set_xticks(x, people, fontsize=8)
    ax.set_ylabel("fraction of the path seeing the target (%)")
    ax.set_title(f"A double agent at w = {weight:g} targeting one person")
    ax.legend(fontsize=8)


def build_figure(summary: dict, title: str | None):
    import matplotlib.pyplot as plt
    fig, (left, right) = plt.subplots(1, 2, figsize=(12, 4.5))
    draw_cameras(left, summary)
    draw_targets(right, summary)
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    return fig


def draw(args: argparse.Namespace) -> int:
    summary = load_summary(Path(args.folder))
    write_figure(lambda: build_figure(summary, args.title), output_prefix(args.output))
    return 0


def main(argv: list[str] | None = None) -> int:
    args = parse_args(sys.argv[1:] if argv is None else argv)
    return run("plot_sensors.py", lambda: draw(args))


if __name__ == "__main__":
    sys.exit(main())
