"""privmap from Python: what a robot's camera sees of people while it plans.

The module wraps privmap's library (docs/python.md): load a scene, build or load a PRM*
roadmap, label its edges with what the camera sees, then answer sweeps over privacy weights,
every weight at once (fronts), audits of any trajectory, or whole experiment files. Arrays are
NumPy views of the library's buffers where the data allows; tables are dicts of columns that
``pandas.DataFrame`` takes as they are. Long calls release the GIL, take an optional
``progress(phase, done, total)`` callable and stop cleanly on Ctrl-C (KeyboardInterrupt).
Bad input raises :class:`InputError` with the one line the ``privmap`` command prints.
"""

from ._privmap import (
    Error,
    Fronts,
    InputError,
    Labels,
    PAPER_WEIGHTS,
    Roadmap,
    Scene,
    Sweep,
    audit,
    build_roadmap,
    draw_queries,
    fronts,
    label,
    run_experiment,
    sweep,
)

for _name in ("Error", "Fronts", "Labels", "Roadmap", "Scene", "Sweep"):
    globals()[_name].__module__ = __name__  # privmap.Scene, not privmap._privmap.Scene
del _name

__all__ = [
    "Error",
    "Fronts",
    "InputError",
    "Labels",
    "PAPER_WEIGHTS",
    "Roadmap",
    "Scene",
    "Sweep",
    "audit",
    "build_roadmap",
    "draw_queries",
    "fronts",
    "label",
    "run_experiment",
    "sweep",
]
