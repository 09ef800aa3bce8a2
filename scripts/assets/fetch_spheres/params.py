"""The fit's tunable numbers, in one place because several stages share them (see the
package docstring for what each stage does with them). Lengths in metres.
"""

from __future__ import annotations


DEFAULT_MARGIN = 0.005  # m: every surface point lies at least this far inside a sphere
DEFAULT_MAX_PROTRUSION = 0.030  # m: bounded fit, protrusion target for every link

# Bounded fit (see the package docstring).
SAMPLE_EDGE = 0.003  # m: surface samples for distance bounds (within SAMPLE_EDGE/sqrt(3))
INDEX_EDGE = 0.01  # m: triangle pieces for exact point-to-surface distances
GRID_CANDIDATES = 2000  # interior grid points as candidate centres
MEDIAL_SAMPLES = 2000  # surface points whose medial (inscribed-ball) centres are candidates
MEDIAL_FRACTIONS = (1.0, 0.6)  # candidates at these fractions of the inscribed-ball radius
MEDIAL_ITERATIONS = 30
BAND_STEP = 0.004  # m: grid of the band of points at distance p outside the mesh
BAND_REACH = 0.03  # m: one band grid serves bounds from p to p + this
ITEM_EDGE_FACTOR = 0.5  # surface pieces have edges <= this times (protrusion - margin)
REFINE_LEVELS = 4  # pieces are split at most this often to fit next to a keep-out
DOMINANCE_ROWS = 8000  # row-dominance reduction for the integer problem up to this size
HOPELESS = 1.7  # a greedy cover this many times the cap: a larger bound is tried at once
GREEDY_EXCESS = 1.3  # typical greedy count / LP bound
ILP_GAP = 0.02  # stop the integer search within this share of the optimum
ILP_NODES = 1000  # or after this many branch-and-bound nodes (the best cover found so far)
LP_ROWS = 1000  # rows per round of the LP's row generation
ROUNDING_ALLOWANCE = 0.0003  # m: the fit aims this far inside its bounds; rounding uses it up
PROTRUSION_STEP = 0.0025  # m: bound increments when a link's sphere cap binds
BISECT_ATTEMPTS = 2  # fits spent narrowing the bound down after the first that fits
PROTRUSION_LIMIT = 0.15  # m: give up beyond this
KEEP_OUT_DISTANCE = 0.013  # m: tucked pose, arm spheres stay this far from the body meshes
KEEP_OUT_CLEARANCE = 0.001  # m: tucked pose, body spheres stay this far from the arm spheres

# k-centre fit (--fit kcentre; see the package docstring).
ELEMENT_EDGE_FRACTION = 1.0 / 40.0
ELEMENT_EDGE_MIN = 0.004  # m
ELEMENT_EDGE_MAX = 0.02  # m
INTERIOR_POINTS = 1500
RESTARTS = 8
LLOYD_ITERATIONS = 40
SHRINK_ROUNDS = 30
CHECK_SAMPLES_PER_M2 = 200_000  # random surface points for the final check
PROTRUSION_DIRECTIONS = 400  # points per sphere for the measured protrusion
ROUND = 1e-4  # m: written precision of centres and radii
