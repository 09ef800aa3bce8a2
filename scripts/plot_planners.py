#!/usr/bin/python3
"""Plot planner studies: how much OMPL's planners let the camera see, and how long they go.

For every planner study folder (the output folder of privmap's planner study: runs.csv,
summary.json, logs/) the figure has one column of two panels, one violin per planner ×
objective (in the order the study ran them):

  * top: the violation fraction of the solved runs' paths (the labels' camera model);
  * bottom: the length ratio (the path's length ÷ the roadmap's shortest path for the query).

Colours name the objective: path length grey, the privacy objective at a preserving weight
(w > 1) blue, at a violating weight (w < −1) vermillion. Means are markers (and printed above),
medians lines; a group with unsolved runs shows solved/total under its name.

Input: runs.csv, columns planner, objective, weight, query, solved, violation_fraction and
length_ratio (others are ignored). Output: OUT_PREFIX.png and OUT_PREFIX.pdf, written
atomically. Errors (a missing folder or file, a missing column, bad numbers) are one line on
stderr and exit status 1, leaving no output behind.

Usage:
    scripts/plot_planners.py STUDY_DIR [STUDY_DIR ...] -o OUT_PREFIX [--title TITLE]
                             [--labels NAME ...]
"""

from __future__ import annotations

import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))

from plotting.cli import (add_column_options, add_output_option, check_labels,  # noqa: E402
                          column_labels, run)
from plotting.io import output_prefix, write_figure  # noqa: E402
from plotting.planner_data import load_planner_study  # noqa: E402
from plotting.planner_figure import build_figure  # noqa: E402


def parse_args(argv: list[str]) -> argparse.Namespace:
    """The command line: the folders, -o (required), --title, --labels."""
    parser = argparse.ArgumentParser(
        description="Violins of violation fraction and length ratio per planner × objective, "
                    "one column per planner study folder.")
    add_column_options(parser, "STUDY_DIR", "a planner study's output folder (runs.csv)")
    add_output_option(parser)
    args = parser.parse_args(argv)
    if args.output is None:
        parser.error("-o OUT_PREFIX is required")
    check_labels(parser, args)
    return args


def draw(args: argparse.Namespace) -> int:
    """Load every study folder and write the figure."""
    studies = [load_planner_study(folder, label)
               for folder, label in zip(args.folders, column_labels(args))]
    write_figure(lambda: build_figure(studies, args.title), output_prefix(args.output))
    return 0


def main(argv: list[str] | None = None) -> int:
    args = parse_args(sys.argv[1:] if argv is None else argv)
    return run("plot_planners.py", lambda: draw(args))


if __name__ == "__main__":
    sys.exit(main())
