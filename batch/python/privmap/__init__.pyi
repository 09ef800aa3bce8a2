"""Type stubs of privmap's Python module (docs/python.md)."""

from os import PathLike
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

_Path = Union[str, PathLike[str]]
#: progress(phase, done, total), called from the calling thread while a long call runs.
_Progress = Optional[Callable[[str, int, int], Any]]
_Columns = Dict[str, np.ndarray]

PAPER_WEIGHTS: Tuple[float, ...]

class Error(RuntimeError):
    """A privmap failure that is not bad input; str() is the command line's line."""

class InputError(Error, ValueError):
    """Bad input; str() is the one line `privmap` prints (file, field, expected and found)."""

class Scene:
    """A scene file loaded for work: robot, obstacles, people, privacy regions, camera."""

    @staticmethod
    def load(file: _Path) -> Scene: ...
    @property
    def file(self) -> str: ...
    @property
    def groups(self) -> List[str]: ...
    @property
    def regions(self) -> List[Dict[str, Any]]:
        """Privacy regions in index order: {'name', 'center', 'radius', 'human'}."""
    @property
    def camera(self) -> Dict[str, float]:
        """{'fov_deg', 'range'}."""

class Roadmap:
    """A PRM* roadmap as flat arrays; array properties are read-only views (no copy)."""

    @staticmethod
    def load(file: _Path) -> Roadmap: ...
    def save(self, file: _Path) -> int:
        """Writes the roadmap file atomically; returns its size in bytes."""
    group: str
    joints: List[str]
    lower: List[float]
    upper: List[float]
    resolution: float
    seed: int
    builder: str
    scene_hash: str
    checksum: str
    vertex_count: int
    edge_count: int
    @property
    def vertices(self) -> npt.NDArray[np.float64]:
        """N x d view: vertex v's configuration in the order of `joints`."""
    @property
    def offsets(self) -> npt.NDArray[np.uint64]:
        """CSR offsets (N + 1, view)."""
    @property
    def targets(self) -> npt.NDArray[np.uint32]:
        """CSR targets (2E, view), ascending per vertex."""
    @property
    def arc_lengths(self) -> npt.NDArray[np.float64]:
        """CSR arc lengths (2E, view)."""
    @property
    def edges(self) -> npt.NDArray[np.uint32]:
        """E x 2 (computed): edge e joins edges[e, 0] < edges[e, 1], canonical order."""
    @property
    def lengths(self) -> npt.NDArray[np.float64]:
        """Each edge's length L (E, computed)."""

class Labels:
    """A roadmap's edge labels; count arrays and length/violation/exposure are views."""

    @staticmethod
    def load(file: _Path, roadmap: Roadmap) -> Labels: ...
    def save(self, file: _Path) -> int: ...
    model: str
    occlusion: bool
    rays: Optional[int]
    resolution: float
    regions: List[str]
    checksum: str
    roadmap_checksum: str
    @property
    def segments(self) -> npt.NDArray[np.uint32]: ...
    @property
    def violating(self) -> npt.NDArray[np.uint32]: ...
    @property
    def exposed_rays(self) -> npt.NDArray[np.uint64]: ...
    @property
    def region_offsets(self) -> npt.NDArray[np.uint64]: ...
    @property
    def region_seen(self) -> npt.NDArray[np.uint32]:
        """K x 2 view: (region, segments seeing it), CSR by edge through region_offsets."""
    @property
    def blocked(self) -> npt.NDArray[np.bool_]: ...
    @property
    def length(self) -> npt.NDArray[np.float64]: ...
    @property
    def violation(self) -> npt.NDArray[np.float64]: ...
    @property
    def exposure(self) -> Optional[npt.NDArray[np.float64]]:
        """None for the analytic model."""
    @property
    def seen(self) -> npt.NDArray[np.float64]:
        """E x R (computed): seen length of region r along edge e."""
    @property
    def cameras(self) -> list[str]:
        """The cameras the labels look through, in label order ('camera': the group's own)."""
    def table(self) -> _Columns:
        """source, target, length, violation, exposure, segments, blocked, seen:<region>..."""

class Sweep:
    """Every query answered at every weight, paired."""

    weights: List[float]
    query_count: int
    solved: int
    unattached: int
    query_seconds: float
    search_seconds: float
    @property
    def queries(self) -> _Columns: ...
    @property
    def runs(self) -> _Columns:
        """runs.csv as columns (NaN where unsolved)."""
    @property
    def summary(self) -> Dict[str, Any]:
        """summary.json as a dict."""
    def runs_csv(self) -> str:
        """runs.csv's text, the bytes `privmap sweep` writes."""
    def path(self, query: int, weight: float) -> Optional[npt.NDArray[np.float64]]: ...

class Fronts:
    """Each query's trade-off between violation and unseen length, every weight at once."""

    query_count: int
    solved: int
    full: bool
    budgets: List[float]
    @property
    def queries(self) -> _Columns: ...
    @property
    def summary(self) -> Dict[str, Any]: ...
    def fronts_csv(self) -> str: ...
    def budgets_csv(self) -> Optional[str]: ...

def build_roadmap(scene: Scene, group: str, *, vertices: Optional[float] = None, seed: int = 1,
                  builder: str = "parallel", threads: int = 0, allow_large: bool = False,
                  progress: _Progress = None) -> Roadmap: ...
def label(scene: Scene, roadmap: Roadmap, *, model: str = "rays", occlusion: bool = True,
          rays: float = 1024, resolution: Optional[float] = None,
          cameras: Sequence[str] = (), threads: int = 0,
          allow_large: bool = False, progress: _Progress = None) -> Labels: ...
def draw_queries(scene: Scene, roadmap: Roadmap, labels: Labels, *, queries: float = 100,
                 seed: int = 1, query_vertices: bool = False, threads: int = 0,
                 allow_large: bool = False, progress: _Progress = None) -> _Columns: ...
def sweep(scene: Scene, roadmap: Roadmap, labels: Labels, *,
          weights: Sequence[float] = PAPER_WEIGHTS, queries: float = 100, seed: int = 1,
          query_vertices: bool = False, cameras: Sequence[str] = (),
          targets: Sequence[str] = (), others_weight: float = 1.0, threads: int = 0,
          allow_large: bool = False, progress: _Progress = None) -> Sweep: ...
def fronts(scene: Scene, roadmap: Roadmap, labels: Labels, *,
           weights: Sequence[float] = PAPER_WEIGHTS, queries: float = 100, seed: int = 1,
           query_vertices: bool = False, full: bool = False,
           budgets: Optional[Sequence[float]] = None, threads: int = 0,
           allow_large: bool = False, progress: _Progress = None) -> Fronts: ...
def audit(scene: Scene, waypoints: npt.ArrayLike, *, group: Optional[str] = None,
          times: Optional[npt.ArrayLike] = None, roadmap: Optional[Roadmap] = None,
          labels: Optional[Labels] = None, epsilon: float = 0.05, model: str = "rays",
          occlusion: bool = True, rays: float = 1024, resolution: Optional[float] = None,
          threads: int = 0, name: str = "trajectory",
          progress: _Progress = None) -> Dict[str, Any]:
    """The audit.jsonl record of the trajectory, plus 'summary' (the CLI's line)."""
def run_experiment(experiment: _Path, *, output: Optional[_Path] = None, threads: int = 0,
                   plots: bool = True) -> Dict[str, Any]: ...
