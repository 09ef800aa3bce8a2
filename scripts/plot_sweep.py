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
                 path_vertices, search_seconds, seen:<region>, ...) are ignored. A study with
                 replicates (`privmap run`'s pooled runs.csv) also has `roadmap_seed` and
                 `query_seed`; with more than one roadmap, each roadmap's mean is drawn as a
                 small diamond beside the violin, so the spread between roadmaps shows beside
                 the spread between queries.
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

The work is done by the plotting package beside this script (sweep_data, sweep_table,
sweep_figure and the helpers shared with plot_crowds.py); this file is the command line.
"""

from __future__ import annotations

import argparse
import os
import sys

# The plotting package sits beside this script, wherever it is run from.
sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))

from plotting.cli import (add_column_options, add_output_option,  # noqa: E402
                          add_table_option, check_labels, check_something_to_do,
                          column_labels, run)
from plotting.io import output_prefix, write_figure  # noqa: E402
from plotting.sweep_data import load_study  # noqa: E402
from plotting.sweep_figure import build_figure  # noqa: E402
from plotting.sweep_table import study_table  # noqa: E402


def parse_args(argv: list[str]) -> argparse.Namespace:
    """The command line; -o is required unless --table is given."""
    parser = argparse.ArgumentParser(
        description="Violin plots of privacy-weight sweeps (paper Fig. 2): violation fraction "
                    "and path length per privacy weight, one column per sweep folder.")
    add_column_options(parser, "SWEEP_DIR",
                       "output folder of `privmap sweep` (runs.csv, manifest.json)")
    add_output_option(parser)
    add_table_option(parser, "a markdown table per study")
    args = parser.parse_args(argv)
    check_something_to_do(parser, args)
    check_labels(parser, args)
    return args


def main(argv: list[str] | None = None) -> int:
    """Load the studies, then write the figure and/or print the tables."""
    args = parse_args(sys.argv[1:] if argv is None else argv)

    def body() -> int:
        studies = [load_study(folder, label, args.table)
                   for folder, label in zip(args.folders, column_labels(args))]
        prefix = output_prefix(args.output) if args.output else None
        if prefix is not None:
            write_figure(lambda: build_figure(studies, args.title), prefix)
        if args.table:
            print("\n\n".join(study_table(study) for study in studies), flush=True)
        return 0

    return run("plot_sweep.py", body)


if __name__ == "__main__":
    sys.exit(main())
