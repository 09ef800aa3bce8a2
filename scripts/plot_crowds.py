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

The work is done by the plotting package beside this script (crowd_data, crowd_stats,
crowd_table, crowd_figure and the helpers shared with plot_sweep.py); this file is the command
line.
"""

from __future__ import annotations

import argparse
import os
import sys

# The plotting package sits beside this script, wherever it is run from.
sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))

from plotting.cli import (add_output_option, add_table_option,  # noqa: E402
                          check_something_to_do, run)
from plotting.crowd_data import load_study  # noqa: E402
from plotting.crowd_figure import build_figure  # noqa: E402
from plotting.crowd_table import crowd_table  # noqa: E402
from plotting.io import output_prefix, write_figure  # noqa: E402


def parse_args(argv: list[str]) -> argparse.Namespace:
    """The command line; -o is required unless --table is given."""
    parser = argparse.ArgumentParser(
        description="Crowd study figure: violation fraction, path length and the occlusion-free "
                    "model's overestimate over the crowd size, per privacy weight.")
    parser.add_argument("folder", metavar="STUDY_DIR",
                        help="crowd study folder of `privmap run` (runs.csv, instances.csv, "
                             "manifest.json)")
    add_output_option(parser)
    parser.add_argument("--title", help="figure and table title (default: from manifest.json, "
                                        "else the folder name)")
    parser.add_argument("--layout", choices=("row", "grid"), default="row",
                        help="one row of panels (default) or a 2x2 grid")
    add_table_option(parser, "a markdown table per crowd size")
    args = parser.parse_args(argv)
    check_something_to_do(parser, args)
    return args


def main(argv: list[str] | None = None) -> int:
    """Load the study, then write the figure and/or print the table."""
    args = parse_args(sys.argv[1:] if argv is None else argv)

    def body() -> int:
        study = load_study(args.folder)
        if args.title:
            study.title = args.title
        table = crowd_table(study) if args.table else None
        prefix = output_prefix(args.output) if args.output else None
        if prefix is not None:
            write_figure(lambda: build_figure(study, study.title, args.layout), prefix)
        if table is not None:
            print(table, flush=True)
        return 0

    return run("plot_crowds.py", body)


if __name__ == "__main__":
    sys.exit(main())
