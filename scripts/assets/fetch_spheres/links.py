"""Fitting each link: runs the chosen fit, rounds, checks coverage, keep-out and protrusion
(failing loudly otherwise), and fits several links in parallel (forked workers; the result does
not depend on --jobs).
"""

from __future__ import annotations

import math
import multiprocessing
import time
import zlib
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from .bounded import fit_bounded_link
from .checks import check_samples, coverage_gap, tightness
from .items import reach_matrix, round_spheres
from .kcentre import cover_items, fit_spheres, radii_for
from .params import ROUNDING_ALLOWANCE
from .robot import LINK_MESHES
from .tucked import keep_out_limit

if TYPE_CHECKING:  # Type names used only in annotations.
    from .mesh_geometry import MeshGeometry
    from .robot import LinkMesh
    from .tucked import Limit


@dataclass
class LinkFit:
    """One link's written spheres (link frame) and the measurements reported for them."""
    link: str
    centres: np.ndarray
    radii: np.ndarray
    gap: float  # max over surface samples of (distance to the nearest sphere boundary)
    volume_ratio: float  # union volume / mesh volume
    protrusion: float  # max distance from the union's boundary to the mesh surface
    target: float  # bounded fit: the protrusion bound used (nan for --fit kcentre)
    seconds: float


def fit_link(spec: LinkMesh, geo: MeshGeometry, args, limit: Limit | None,
             fitted: dict[str, LinkFit]) -> LinkFit:
    """Fit one link by the chosen method, round, and check the result: every item held with the
    margin, the coverage gap of random surface samples, the keep-out and the protrusion bound."""
    start = time.perf_counter()
    margin = args.margin
    tris = geo.tris
    seed = zlib.crc32(spec.link.encode())
    if args.fit == "bounded":
        centres, radii, items, target = fit_bounded_link(spec, geo, args.max_protrusion, margin,
                                                         limit, fitted, args.verbose)
        reach = reach_matrix(items, centres)
    else:
        cover = cover_items(tris)
        if spec.mirror_of:
            source = fitted[spec.mirror_of]
            centres = source.centres * np.array([1.0, -1.0, 1.0])
            radii = radii_for(cover, centres, margin)
        else:
            centres, radii = fit_spheres(cover, spec.spheres, margin, seed)
        centres, radii = round_spheres(cover, centres, radii, margin)
        reach, target = reach_matrix(cover, centres), math.nan

    held = reach + margin <= radii[None] + 1e-9
    if not held.any(axis=1).all():
        raise RuntimeError(f"{spec.link}: {int((~held.any(axis=1)).sum())} surface pieces uncovered")
    gap = coverage_gap(check_samples(tris, seed + 1), centres, radii)
    if gap > -margin + 1e-9:
        raise RuntimeError(f"{spec.link}: coverage gap {gap:.6f} m exceeds -margin")
    if limit is not None and not spec.mirror_of:
        room = limit(centres, np.full(len(radii), np.inf)) + ROUNDING_ALLOWANCE
        if (radii > room + 1e-9).any():
            raise RuntimeError(f"{spec.link}: a sphere breaks the tucked-pose keep-out by "
                               f"{(radii - room).max():.6f} m")
    ratio, protrusion = tightness(geo, centres, radii)
    if args.fit == "bounded" and protrusion > target + 1e-6:
        raise RuntimeError(f"{spec.link}: protrusion {protrusion:.6f} m exceeds its bound {target:g} m")
    return LinkFit(spec.link, centres, radii, gap, ratio, protrusion, target,
                   time.perf_counter() - start)


_JOB: dict = {}  # what forked workers of fit_links read


def _fit_job(link: str) -> LinkFit:
    """Fit one link in a worker (its inputs come from _JOB, set before the workers fork)."""
    geometries, args, fits = _JOB["geometries"], _JOB["args"], _JOB["fits"]
    spec = next(s for s in LINK_MESHES if s.link == link)
    limit = keep_out_limit(link, geometries, fits) if args.fit == "bounded" and not spec.mirror_of else None
    return fit_link(spec, geometries[link], args, limit, fits)


def fit_links(links: list[str], geometries: dict[str, MeshGeometry], args, fits: dict[str, LinkFit]):
    """Fit the links (each on its own, given the earlier fits), --jobs at a time; yields the
    fits in the order of links. The result does not depend on --jobs."""
    _JOB.update(geometries=geometries, args=args, fits=dict(fits))
    jobs = min(args.jobs, len(links))
    if jobs <= 1:
        yield from map(_fit_job, links)
        return
    with multiprocessing.get_context("fork").Pool(jobs) as pool:
        yield from pool.imap(_fit_job, links)
