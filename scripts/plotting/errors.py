"""The error type of the figure scripts.

A PlotError is a problem with the input or output that ends a run with a one-line message on
stderr and exit status 1 (see cli.run); anything else is a bug and keeps its traceback.
"""


class PlotError(Exception):
    """A problem with the input or output that ends the run with a one-line message."""
