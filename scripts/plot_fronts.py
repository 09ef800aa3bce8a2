#!/usr/bin/python3
"""Plot trade-off fronts: every privacy weight at once, one column per study.

For every front folder (the output of `privmap front ... -o DIR`, or studies/<study>.fronts of
`privmap run`) the figure has three panels:

  * the mean violation fraction of the optimal paths as an exact step function of the
    privacy weight w over [-100, -1] and [1, 100] (curves.csv), the sweep's weights marked
    with its own means when --sweeps is given (they lie on the curve);
  * the mean length ratio (to the agnostic path of the same query) the same way;
  * per query, its hull: the paths optimal for some weight as (length ratio, violation
    fraction), joined by thin lines (fronts.csv), and the median over queries at each w.

Output: OUT_PREFIX.png and OUT_PREFIX.pdf, written atomically. Errors (a missing folder or
file, a missing column) are one line on stderr and exit status 1, leaving no output behind.

With --each, one figure per FRONT_DIR as well (its column alone), written before the whole.

Usage:
    scripts/plot_fronts.py FRONT_DIR [FRONT_DIR ...] -o OUT_PREFIX [--title TITLE]
                           [--labels NAME ...] [--sweeps SWEEP_DIR ...] [--each PREFIX ...]
"""

from __future__ import annotations

import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))

from plotting.cli import add_column_options, add_output_option, run  # noqa: E402
from plotting.front_data import load_front  # noqa: E402
from plotting.front_figure import build_figure  # noqa: E402
from plotting.io import output_prefix, write_figure  # noqa: E402


DESCRIPTION = ("Trade-off fronts: mean violation fraction and length ratio over every privacy "
               "weight, and every query's hull, one column per front folder.")


def parse_args(argv: list[str]) -> argparse.Namespace:
    """The command line: the folders, -o (required), --title, --labels, --sweeps."""
    parser = argparse.ArgumentParser(description=DESCRIPTION)
    add_column_options(parser, "FRONT_DIR", "output folder of `privmap front` (curves.csv, ...)")
    parser.add_argument("--sweeps", nargs="+", metavar="SWEEP_DIR",
                        help="the sweep folder of each FRONT_DIR, whose weights are marked")
    parser.add_argument("--each", nargs="+", metavar="PREFIX",
                        help="also one figure per FRONT_DIR, PREFIX.png and PREFIX.pdf each "
                             "(one Python start-up for all)")
    add_output_option(parser)
    args = parser.parse_args(argv)
    if args.output is None:
        parser.error("-o OUT_PREFIX is required")
    for option in ("labels", "sweeps", "each"):
        given = getattr(args, option)
        if given is not None and len(given) != len(args.folders):
            parser.error(f"--{option}: {len(given)} for {len(args.folders)} folder(s)")
    return args


def draw(args: argparse.Namespace) -> int:
    """Load every front folder (and its sweep) and write the figure."""
    count = len(args.folders)
    labels, sweeps = args.labels or [None] * count, args.sweeps or [None] * count
    studies = [load_front(args.folders[i], labels[i], sweeps[i]) for i in range(count)]
    for study, prefix in zip(studies, args.each or []):
        write_figure(lambda: build_figure([study], None), output_prefix(prefix))
    write_figure(lambda: build_figure(studies, args.title), output_prefix(args.output))
    return 0


def main(argv: list[str] | None = None) -> int:
    args = parse_args(sys.argv[1:] if argv is None else argv)
    return run("plot_fronts.py", lambda: draw(args))


if __name__ == "__main__":
    sys.exit(main())
