"""Fitting the Fetch URDF's collision spheres: the library behind make_fetch_urdf.py.

Modules, in the order the work flows:

  robot           the Fetch joint table, which links get spheres, the tucked pose
  params          the fit's tunable numbers
  mesh            reading the binary STL collision meshes; triangle measures
  subdivision     splitting triangles small, grids over boxes
  inside          point-in-mesh tests (ray parity, majority vote)
  mesh_geometry   distances to a link's surface, candidate centres, the distance-p band
  items           what a cover must hold; reach per centre; rounding the written spheres
  enclosing_ball  minimum enclosing balls (Welzl)
  kcentre         the k-centre fit (--fit kcentre)
  set_cover       greedy cover and the set-cover LP/ILP (HiGHS via scipy)
  bounded         the bounded-protrusion fit (default)
  tucked          forward kinematics, the tucked-pose keep-out and its check
  checks          coverage gap and tightness of the written spheres
  links           fitting one link with all checks; several links in parallel
  urdf            the URDF text

The method, in full:

The URDF has two parts, both produced here:

Kinematics
    The table JOINTS in robot.py holds the published Fetch numbers (joint names and types,
    parent and child links, origins, axes, limits). It is data of the package: nothing is read
    from a reference URDF at run time. Continuous joints get no lower/upper limit (the loader bounds
    them to [-pi, pi]). Visuals and inertials are left out: privmap only uses collision spheres.

Collision spheres
    Each link listed in LINK_MESHES gets spheres that cover its Fetch collision mesh (binary
    STL, read from --meshes, placed by the link's collision origin). The cover is exact, not
    sampled: every point of the mesh surface lies at least --margin inside some sphere. What
    is covered ("items"): the surface split by longest-edge bisection into small triangles (a
    sphere contains a triangle exactly when it contains its three corners, so "all three
    corners within radius - margin of one sphere" certifies the whole surface), plus grid
    points inside the solid (about INTERIOR_POINTS, found by ray parity along x, y and z with
    a majority vote) as one-point items, so the spheres also fill the solid.

    Protrusion, the quantity the default fit bounds: the largest distance from a point of the
    union of a link's spheres to the link's mesh, points inside the mesh counting 0 (the
    one-sided Hausdorff distance from the union to the solid: how far the spheres reach into
    free space around the link).

    Bounded fit (default, --fit bounded). Each link gets the fewest spheres whose protrusion
    is at most a bound p. p starts at --max-protrusion; while the cover needs more spheres
    than the link's cap (LinkMesh.max_spheres), p grows in PROTRUSION_STEP steps (a guess
    from the count first, then up to BISECT_ATTEMPTS bisection steps back down). Per p:

    1. Items: surface triangles with edges <= ITEM_EDGE_FACTOR * (p - margin) (and the
       k-centre rule below), split further where the tucked-pose keep-out (below) leaves
       too little room, until a sphere centred at the piece's own centroid could hold it;
       so a cover always exists.
    2. Candidate centres inside the mesh: a grid of about GRID_CANDIDATES points, plus for
       about MEDIAL_SAMPLES surface points the centre of the largest inscribed ball touching
       there (shrinking-ball iteration: an approximate medial axis) and points MEDIAL_FRACTIONS
       of the way to it, plus, for pieces no candidate holds, the piece centroid. Each gets
       the largest radius the bound allows, r(c) = max(depth(c) + p, dist(c, band) - delta):
       a. depth(c) is the exact distance from c to the surface. A point x of the ball outside
          the mesh is reached from c across the surface at some s with |s - c| >= depth(c),
          so its distance to the mesh is at most |x - s| <= r - depth(c) <= p.
       b. band: grid points (spacing BAND_STEP) outside the mesh whose distance to it may be
          p, so that every point at distance exactly p has one within delta = BAND_STEP *
          sqrt(3) / 2. A ball around c (inside) that reached a point farther than p would
          cross distance p at some y with |y - c| <= r, and y has a band point within delta:
          impossible when r <= dist(c, band) - delta. This lets spheres span slots and
          pockets (torso_lift_link, base_link) where depth alone is small.
       The distances come from surface samples (spacing SAMPLE_EDGE; the exact distance is
       within SAMPLE_EDGE / sqrt(3) below) and, for depth, exact point-triangle distances.
    3. Set cover: the fewest candidates that hold every item (each with margin). The LP
       relaxation is solved by row generation (HiGHS via scipy.optimize), then the integer
       problem over the LP's support and a greedy cover (within ILP_GAP, at most ILP_NODES
       nodes); costs are 1 plus a 1e-3 share of the radius, so among equal counts smaller
       spheres win. Then each sphere (largest first) shrinks to what the items only it holds
       need; centres stay, so every bound above still holds.
    4. Centres are rounded to 0.1 mm, radii recomputed from the rounded centres and rounded
       up; the fit aims ROUNDING_ALLOWANCE inside every bound so the written numbers keep it.

    Tucked pose. In Fetch's stowed pose TUCKED the real meshes of the arm and the body
    (TUCKED_ARM, TUCKED_BODY) are only 21-58 mm apart. The arm links are fitted first, and
    with an extra bound: in the tucked pose an arm sphere stays KEEP_OUT_DISTANCE from the
    body meshes. The body links are fitted next and stay KEEP_OUT_CLEARANCE from those arm
    spheres. So in the tucked pose no arm sphere touches a body sphere, by construction;
    the script checks it and reports the closest pair. Pairs that privmap treats as adjacent
    (shoulder_pan_link / torso_lift_link) are exempt.

    k-centre fit (--fit kcentre; the earlier method, no protrusion bound): LinkMesh.spheres
    spheres per link by Lloyd iterations for the k-centre problem, from a principal-axis
    start and RESTARTS farthest-point starts (each item goes to the centre whose sphere
    would need the smallest radius to hold it, then each centre moves to the minimum
    enclosing ball of its items, by Welzl's algorithm on a growing core set); shrinking
    (each sphere, largest first, replaced by the minimum enclosing ball of the items no other
    sphere holds); the start with the smallest union volume wins; rounding as above. Its
    items have edges <= ELEMENT_EDGE_FRACTION of the link's bounding-box diagonal, clamped
    to [ELEMENT_EDGE_MIN, ELEMENT_EDGE_MAX].

    Both fits check the written spheres against the mesh again: every item, every mesh
    vertex and edge midpoint and area-weighted random surface points must lie at least
    margin inside a sphere; the bounded fit also re-checks the keep-out and measures the
    protrusion (below), which must not exceed the link's bound. The script fails otherwise.
    The left finger and wheel reuse the right one's centres mirrored in y (radii are refitted
    on their own mesh), so the pairs are symmetric. Everything is deterministic (seeded from
    the link name where random), so two runs write identical bytes, whatever --jobs.

    Per link the script reports on stderr: sphere count and cap; the protrusion bound used;
    the coverage gap, the largest distance from a surface point to the nearest sphere
    boundary (negative: inside, and at most -margin); the union volume over the mesh volume;
    the measured protrusion: PROTRUSION_DIRECTIONS points on each sphere (Fibonacci lattice)
    that lie in no other sphere and outside the mesh, the largest exact distance from one of
    them to the mesh; and the seconds spent. Then the closest arm/body pair in the tucked pose.

Notes
    The margin (default 5 mm) is pure clearance: the cover is exact, so no part of it is
    spent on sampling gaps. Interior points are covered at grid resolution only (small
    pockets between spheres deep inside a link are possible and harmless); next to the
    keep-out an interior point no sphere may hold is left out.
    Sharp convex edges and the margin set the sphere count: a sphere that holds a 90-degree
    edge with margin m and protrudes at most p from both faces holds at most 2 sqrt(2) (p - m)
    of it, and the flat end cap of an arm tube of radius a (about 52 mm) is held by a single
    sphere only when p - m >= a / (1 + sqrt(2)), about 21.5 mm. Hence the 30 mm default, at
    which the arm links need 2-9 spheres each, and the caps, under which the large boxy links
    (base, torso, bellows) end near 45-50 mm (about 200 spheres in all; see the table).
    Run time: about 2-3 minutes with two cores (--jobs), 4-5 with one; needs scipy
    (Debian: python3-scipy) besides numpy.
    base_link and the wheels reach below z = 0, so they must be exempt from the floor test.
    The published numbers give the wheel, torso_lift and torso_fixed joints a roll of
    -6.1e-17 rad; it is written as 0.
"""
