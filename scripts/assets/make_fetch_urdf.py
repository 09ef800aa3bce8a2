#!/usr/bin/python3
"""Write privmap's Fetch robot model, scenes/robots/fetch.urdf.

The URDF holds the Fetch kinematics (the published joint numbers, kept as data in
fetch_spheres/robot.py) and, per link, collision spheres fitted to the Fetch collision meshes
(binary STL, from --meshes): every point of each mesh surface lies at least --margin inside a
sphere (an exact cover of the finely split surface, not a sampled one), with the fewest spheres
(a set-cover LP/ILP) whose union reaches at most --max-protrusion beyond the mesh (raised per
link where its sphere cap binds), and the tucked arm clear of the body. The method is described
in full in the docstring of the fetch_spheres package beside this script; this file is the
command line. Everything is deterministic: two runs write identical bytes, whatever --jobs.

Per link a line on stderr reports sphere count and cap, the protrusion bound, the coverage gap,
the union/mesh volume ratio, the measured protrusion and the seconds spent; then the closest
arm/body pair in the tucked pose. About 2-3 minutes with two cores (--jobs), 4-5 with one;
needs scipy (Debian: python3-scipy) besides numpy.

Usage:
    scripts/assets/make_fetch_urdf.py                 # writes scenes/robots/fetch.urdf
    scripts/assets/make_fetch_urdf.py --check         # exit 1 if that file is out of date
    scripts/assets/make_fetch_urdf.py -v              # also report each bounded fit attempt
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import time
from pathlib import Path

# asset_output and the fetch_spheres package sit beside this script, wherever it is run from.
sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))

from asset_output import write_or_check  # noqa: E402
from fetch_spheres.mesh import link_triangles  # noqa: E402
from fetch_spheres.params import DEFAULT_MARGIN, DEFAULT_MAX_PROTRUSION  # noqa: E402
from fetch_spheres.robot import LINK_MESHES, TUCKED_BODY, check_tables  # noqa: E402
from fetch_spheres.tucked import tucked_clearances  # noqa: E402
from fetch_spheres.urdf import urdf_text  # noqa: E402

try:  # Debian: python3-scipy; the fits need it (checked in main before they are imported)
    import scipy.optimize  # noqa: F401
    import scipy.sparse  # noqa: F401
    import scipy.spatial  # noqa: F401
    HAVE_SCIPY = True
except ImportError:  # pragma: no cover - reported by main()
    HAVE_SCIPY = False

REPO_ROOT = Path(__file__).resolve().parents[2]
DEFAULT_MESHES = REPO_ROOT.parent / "shared" / "reference" / "fetch" / "collision_meshes"
DEFAULT_OUT = REPO_ROOT / "scenes" / "robots" / "fetch.urdf"


def main() -> int:
    """Parse the command line, fit every link (the arm, then mirrored links, then the body)
    and write the URDF, or with --check compare it with the committed file."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--meshes", type=Path, default=DEFAULT_MESHES,
                        help="folder of the Fetch collision meshes (default: %(default)s)")
    parser.add_argument("-o", "--output", type=Path, default=DEFAULT_OUT,
                        help="URDF to write (default: %(default)s)")
    parser.add_argument("--margin", type=float, default=DEFAULT_MARGIN,
                        help="m; every surface point lies at least this far inside a sphere "
                             "(default: %(default)s)")
    parser.add_argument("--fit", choices=("bounded", "kcentre"), default="bounded",
                        help="bounded: fewest spheres within a protrusion bound (default); "
                             "kcentre: the LinkMesh sphere counts, no bound")
    parser.add_argument("--max-protrusion", type=float, default=DEFAULT_MAX_PROTRUSION,
                        help="m; bounded fit: protrusion target for every link, raised per link "
                             "where its sphere cap binds (default: %(default)s)")
    parser.add_argument("--check", action="store_true",
                        help="do not write; exit 1 if the output file differs from what would be written")
    parser.add_argument("-j", "--jobs", type=int, default=min(4, os.cpu_count() or 1),
                        help="links fitted in parallel (default: %(default)s)")
    parser.add_argument("-v", "--verbose", action="store_true",
                        help="report each bounded fit attempt on stderr")
    args = parser.parse_args()
    if args.margin < 0:
        parser.error("--margin must be >= 0")
    if args.fit == "bounded" and args.max_protrusion < args.margin + 0.002:
        parser.error("--max-protrusion must be at least --margin + 0.002")
    if not HAVE_SCIPY:
        print("error: scipy is required (Debian: apt install python3-scipy)", file=sys.stderr)
        return 1
    from fetch_spheres.links import LinkFit, fit_links
    from fetch_spheres.mesh_geometry import MeshGeometry

    if not args.meshes.is_dir():
        parser.error(f"--meshes {args.meshes}: not a folder")
    check_tables()
    started = time.perf_counter()
    fits: dict[str, LinkFit] = {}
    print(f"{'link':24s} {'spheres':>7s} {'cap':>4s} {'bound mm':>8s} {'gap mm':>7s} "
          f"{'vol ratio':>9s} {'protr. mm':>9s} {'s':>5s}", file=sys.stderr)
    specs = {spec.link: spec for spec in LINK_MESHES}
    try:
        geometries = {spec.link: MeshGeometry(link_triangles(spec, args.meshes)) for spec in LINK_MESHES}
        # The arm before the body: the body's tucked-pose keep-out needs the arm's spheres.
        # Mirrored links follow their source.
        first = [s.link for s in LINK_MESHES if s.link not in TUCKED_BODY and not s.mirror_of]
        mirrors = [s.link for s in LINK_MESHES if s.mirror_of]
        for phase in (first, mirrors, list(TUCKED_BODY)):
            for fit in fit_links(phase, geometries, args, fits):
                fits[fit.link] = fit
                spec = specs[fit.link]
                bound = f"{fit.target * 1000:8.1f}" if not math.isnan(fit.target) else f"{'-':>8s}"
                print(f"{fit.link:24s} {len(fit.radii):7d} {spec.max_spheres:4d} {bound} "
                      f"{fit.gap * 1000:7.1f} {fit.volume_ratio:9.2f} {fit.protrusion * 1000:9.1f} "
                      f"{fit.seconds:5.1f}", file=sys.stderr, flush=True)
    except (OSError, ValueError, RuntimeError) as error:
        print(f"error: {error}", file=sys.stderr)
        return 1
    total = sum(len(f.radii) for f in fits.values())
    print(f"{'total':24s} {total:7d}   ({time.perf_counter() - started:.0f} s)", file=sys.stderr)
    clear = tucked_clearances(fits)
    overlaps = [f"{a}/{b} {d * 1000:.1f} mm" for d, a, b in clear if d < 0]
    print(f"tucked pose, arm vs body spheres: closest {clear[0][1]}/{clear[0][2]} "
          f"{clear[0][0] * 1000:.1f} mm; " + (f"overlapping: {', '.join(overlaps)}" if overlaps
                                               else "no overlap"), file=sys.stderr)

    text = urdf_text(fits, args)
    return write_or_check(args.output, text, args.check, "scripts/assets/make_fetch_urdf.py")


if __name__ == "__main__":
    sys.exit(main())
