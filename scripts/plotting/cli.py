"""Command-line pieces the figure scripts share: the folders, -o, --title, --labels and --table
options, the check that there is something to do, and the error handling of main().
"""

from __future__ import annotations

import argparse
import os
import sys

from .errors import PlotError


def add_output_option(parser: argparse.ArgumentParser) -> None:
    """-o OUT_PREFIX, as both scripts spell it."""
    parser.add_argument("-o", "--output", metavar="OUT_PREFIX",
                        help="write OUT_PREFIX.png and OUT_PREFIX.pdf")


def add_column_options(parser: argparse.ArgumentParser, metavar: str, what: str) -> None:
    """The folders (one figure column each), --title and --labels, as the sweep and front
    scripts spell them."""
    parser.add_argument("folders", nargs="+", metavar=metavar, help=what)
    parser.add_argument("--title", help="figure title (default: none)")
    parser.add_argument("--labels", nargs="+", metavar="NAME",
                        help=f"column titles, one per {metavar} (default: from manifest.json)")


def add_table_option(parser: argparse.ArgumentParser, what: str) -> None:
    """--table, printing `what` to stdout."""
    parser.add_argument("--table", action="store_true", help=f"print {what} to stdout")


def check_something_to_do(parser: argparse.ArgumentParser, args: argparse.Namespace) -> None:
    """-o is required unless --table is given (exits with a usage error)."""
    if args.output is None and not args.table:
        parser.error("nothing to do: give -o OUT_PREFIX and/or --table")


def check_labels(parser: argparse.ArgumentParser, args: argparse.Namespace) -> None:
    """--labels, when given, names every folder (exits with a usage error otherwise)."""
    if args.labels is not None and len(args.labels) != len(args.folders):
        parser.error(f"--labels: {len(args.labels)} name(s) for {len(args.folders)} folder(s)")


def column_labels(args: argparse.Namespace) -> list:
    """The --labels, or None for every folder (each then titles itself)."""
    return args.labels or [None] * len(args.folders)


def run(script: str, body) -> int:
    """Run body() and return its status; a PlotError becomes "SCRIPT: error: ..." on stderr
    and status 1, a reader of stdout that went away (e.g. `| head`) is not an error."""
    try:
        return body()
    except BrokenPipeError:
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0
    except PlotError as error:
        print(f"{script}: error: {error}", file=sys.stderr)
        return 1
