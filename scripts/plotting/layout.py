"""The look both figures share: fonts, grid, tick labels and the header above the panels.

The header is the figure title (optional) and one or more legends stacked under it, each with
as few rows as fit the figure's width; the panels are then laid out below it with the gap
between the legend and the panel titles closed.
"""

from __future__ import annotations

# Fonts embedded as TrueType (type 42) so the PDF's text stays text.
FIGURE_STYLE = {"pdf.fonttype": 42, "ps.fonttype": 42, "font.family": "DejaVu Sans"}
HEADER_PAD_IN = 0.05    # gap below the title and below the legends
TICK_FONT_SIZE = 8.5
LEGEND_FONT_SIZE = 8.5
GRID_COLOUR = "#e3e3e3"
GRID_WIDTH = 0.6


def style_axes(ax, grid_axis: str = "both") -> None:
    """Y tick labels in the shared size and a light grid drawn below the data."""
    ax.tick_params(axis="y", labelsize=TICK_FONT_SIZE)
    ax.grid(axis=grid_axis, color=GRID_COLOUR, linewidth=GRID_WIDTH, zorder=0)
    ax.set_axisbelow(True)


def header_pad(fig) -> float:
    """HEADER_PAD_IN as a fraction of the figure's height."""
    return HEADER_PAD_IN / fig.get_figheight()


def add_title(fig, title: str | None, fontsize: float, top: float, pad: float) -> float:
    """The figure title at the top (when given); returns the figure fraction below it (less
    pad), or top unchanged without a title."""
    if not title:
        return top
    heading = fig.suptitle(title, fontsize=fontsize, y=top, va="top")
    return heading.get_window_extent(fig.canvas.get_renderer()).y0 / fig.bbox.height - pad


def add_legend(fig, handles: list, top: float, column_counts, **style) -> float:
    """A legend centred below top, with the first of column_counts whose width fits the
    figure (the last one is taken regardless); returns its bottom as a figure fraction."""
    renderer = fig.canvas.get_renderer()
    column_counts = list(column_counts)
    for legend_columns in column_counts:
        legend = fig.legend(handles=handles, loc="upper center", ncol=legend_columns,
                            fontsize=LEGEND_FONT_SIZE, frameon=False,
                            bbox_to_anchor=(0.5, top), **style)
        extent = legend.get_window_extent(renderer)
        if extent.width <= fig.bbox.width or legend_columns == column_counts[-1]:
            break
        legend.remove()
    return extent.y0 / fig.bbox.height


def fit_panels_below(fig, top_axes, top: float) -> None:
    """Lay the panels out under the header (figure fraction top). tight_layout leaves a
    generous margin under its rect; it is closed so that the titles of the top row of panels
    (top_axes; removed axes are skipped) sit just below the header."""
    renderer = fig.canvas.get_renderer()
    fig.tight_layout(rect=(0.0, 0.0, 1.0, top), h_pad=1.2, w_pad=1.0)
    overhang = max(ax.get_tightbbox(renderer).y1 - ax.get_window_extent(renderer).y1
                   for ax in top_axes if ax.figure is fig)
    fig.subplots_adjust(top=top - overhang / fig.bbox.height)
