"""Shared code of the figure scripts plot_sweep.py and plot_crowds.py.

The package sits beside the scripts, which put their own folder on sys.path to import it.
Importing it selects matplotlib's Agg backend (files only, no display), so every module may
import pyplot afterwards.

  errors         PlotError, the one-line error both scripts report
  weights        privacy-weight kinds, their order, colours and tick labels
  io             manifest.json, CSV opening, the output prefix and the atomic PNG+PDF writer
  layout         shared figure style: fonts, grids, the title/legend header above the panels
  tables         markdown tables and the number format of their cells
  cli            the command-line pieces both scripts share
  sweep_*        plot_sweep.py: reading a sweep, its table and its violin figure
  crowd_*        plot_crowds.py: reading a crowd study, its table and its curves figure
"""

import matplotlib

matplotlib.use("Agg")
