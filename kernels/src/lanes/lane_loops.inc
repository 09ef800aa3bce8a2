// The lane loops, one copy per instruction set: portable.cpp and avx512.cpp each include this
// file inside their own namespace (PRIVMAP_LANE_NAMESPACE), compiled with their own flags.
// Everything here is either an entry point of that namespace or in an anonymous namespace, and
// only lane_job.hpp is included (sin and cos come from the driver), so no
// weak symbol is emitted (see lane_job.hpp).
//
// Forward kinematics follows kinematic_tree.cpp operation by operation (IEEE double, no FMA:
// kernels/CMakeLists.txt gives -ffp-contract=off), so a pose is the same bits as the scalar
// forwardKinematics gives; the tests check it. The obstacle and pair tests keep a margin
// instead: a lane is clear only when every distance clears its contact by the margin, hit only
// when a contact is deeper than the margin, and unsure in between.

#if defined(__clang__)
#define PRIVMAP_LANE_LOOP _Pragma("clang loop unroll(disable)")
#else
#define PRIVMAP_LANE_LOOP _Pragma("GCC unroll 1") _Pragma("GCC ivdep")
#endif

namespace {

constexpr std::size_t L = kLaneCount;

// W lanes at a time as GCC's vector extensions, W by the instruction set (PRIVMAP_LANE_BYTES:
// one AVX-512 register of 8 doubles in avx512.cpp, one SSE2 register of 2 in portable.cpp).
// Loads need not be aligned. The obstacle and pair tests are written with them so that each
// step is one vector operation whatever the compiler's loop vectoriser decides.
constexpr std::size_t W = PRIVMAP_LANE_BYTES / 8;
static_assert(L % W == 0, "a batch is whole vectors");
typedef double Lanes __attribute__((vector_size(PRIVMAP_LANE_BYTES)));
typedef double LanesUnaligned __attribute__((vector_size(PRIVMAP_LANE_BYTES), aligned(8)));
typedef long long Mask __attribute__((vector_size(PRIVMAP_LANE_BYTES)));

inline Lanes load(const double* p) { return *reinterpret_cast<const LanesUnaligned*>(p); }
inline Lanes splat(double v) { return Lanes{} + v; }
inline Lanes lanesMax(Lanes a, Lanes b) { return a > b ? a : b; }
inline Lanes lanesAbs(Lanes a) { return a < 0.0 ? -a : a; }
// kHit where d2 < in2, else kUnsure where d2 < out2, else kClear.
inline Mask verdict(Lanes d2, Lanes in2, Lanes out2) {
  return ((d2 < in2) & static_cast<long long>(kHit)) |
         ((d2 >= in2) & (d2 < out2) & static_cast<long long>(kUnsure));
}
inline void storeFlags(Mask m, std::uint8_t* out) {
  for (std::size_t l = 0; l < W; ++l) out[l] |= static_cast<std::uint8_t>(m[l]);
}

// Row r of a 3×3 product, a·b over three terms, in the order Eigen's fixed-size products give
// with SSE2 (the baseline): rows 0 and 1 as one packet accumulated left to right, row 2 alone
// as a reduction that adds the last two terms first.
inline double dot3(int row, double a0, double a1, double a2, double b0, double b1, double b2) {
  return row < 2 ? a0 * b0 + a1 * b1 + a2 * b2 : a0 * b0 + (a1 * b1 + a2 * b2);
}

// The joint's local rotation lr[9][lane] and translation lt[3][lane] (kinematic_tree.cpp's
// first half), one case per loop so that each loop is straight-line code over the lanes.
inline void localTransforms(const LaneJoint& j, const FkJob& job, double* __restrict lr,
                            double* __restrict lt) {
  const double* o = j.origin;
  for (int r = 0; r < 3; ++r)
    for (std::size_t l = 0; l < L; ++l) lt[r * L + l] = o[9 + r];
  if (j.kind == LaneJointKind::Revolute && j.coordinate_axis >= 0) {
    const double* __restrict cq = job.cos_q + static_cast<std::size_t>(j.variable) * L;
    const double* __restrict sq = job.sin_q + static_cast<std::size_t>(j.variable) * L;
    const int k = j.coordinate_axis, a = (k + 1) % 3, b = (k + 2) % 3;
    const bool positive = j.axis_sign > 0.0;
    for (int r = 0; r < 3; ++r) {
      const double ok = o[r * 3 + k], oa = o[r * 3 + a], ob = o[r * 3 + b];
      double* __restrict rk = lr + (r * 3 + k) * L;
      double* __restrict ra = lr + (r * 3 + a) * L;
      double* __restrict rb = lr + (r * 3 + b) * L;
      PRIVMAP_LANE_LOOP for (std::size_t l = 0; l < L; ++l) {
        const double c = cq[l];
        const double s = positive ? sq[l] : -sq[l];
        rk[l] = ok;
        ra[l] = c * oa + s * ob;
        rb[l] = c * ob - s * oa;
      }
    }
  } else if (j.kind == LaneJointKind::Revolute) {
    const double* __restrict cq = job.cos_q + static_cast<std::size_t>(j.variable) * L;
    const double* __restrict sq = job.sin_q + static_cast<std::size_t>(j.variable) * L;
    const double x = j.axis[0], y = j.axis[1], z = j.axis[2];
    PRIVMAP_LANE_LOOP for (std::size_t l = 0; l < L; ++l) {
      const double c = cq[l], s = sq[l];
      const double t = 1.0 - c;
      const double tx = t * x, ty = t * y, tz = t * z;
      const double sx = s * x, sy = s * y, sz = s * z;
      const double m0 = tx * x + c, m1 = tx * y - sz, m2 = tx * z + sy;
      const double m3 = tx * y + sz, m4 = ty * y + c, m5 = ty * z - sx;
      const double m6 = tx * z - sy, m7 = ty * z + sx, m8 = tz * z + c;
      for (int r = 0; r < 3; ++r) {
        const double o0 = o[r * 3], o1 = o[r * 3 + 1], o2 = o[r * 3 + 2];
        lr[(r * 3 + 0) * L + l] = dot3(r, o0, o1, o2, m0, m3, m6);
        lr[(r * 3 + 1) * L + l] = dot3(r, o0, o1, o2, m1, m4, m7);
        lr[(r * 3 + 2) * L + l] = dot3(r, o0, o1, o2, m2, m5, m8);
      }
    }
  } else {
    for (int e = 0; e < 9; ++e)
      for (std::size_t l = 0; l < L; ++l) lr[e * L + l] = o[e];
    if (j.kind == LaneJointKind::Prismatic) {
      const double* __restrict q = job.q + static_cast<std::size_t>(j.variable) * L;
      for (int r = 0; r < 3; ++r) {
        const double o0 = o[r * 3], o1 = o[r * 3 + 1], o2 = o[r * 3 + 2];
        PRIVMAP_LANE_LOOP for (std::size_t l = 0; l < L; ++l) {
          const double ax = j.axis[0] * q[l], ay = j.axis[1] * q[l], az = j.axis[2] * q[l];
          lt[r * L + l] += dot3(r, o0, o1, o2, ax, ay, az);
        }
      }
    }
  }
}

// Sphere i's lanes [c, c + W) against the world.
inline void obstacleChunk(const WorldJob& w, const ObstacleJob& job, double m, std::size_t i,
                          std::size_t c) {
  {
    const std::size_t at = i * L + c;
    const Lanes x = load(job.x + at), y = load(job.y + at), z = load(job.z + at);
    const double r = job.r[i];
    const double in = r - m, out = r + m;
    const Lanes in2 = splat(in > 0.0 ? in * in : -1.0);  // no hit is sure within the margin
    const Lanes out2 = splat(out * out);
    Mask flags = {};
    if (w.has_floor && job.check_floor[i]) {
      const Lanes above = z - w.floor_height;
      flags |= ((above < in) & static_cast<long long>(kHit)) |
               ((above >= in) & (above < out) & static_cast<long long>(kUnsure));
    }
    if (r > 0.0) {  // a point never overlaps a box, ball, cylinder or mesh
      for (std::size_t b = 0; b < w.boxes; ++b) {
        const double* t = w.box_pose + 12 * b;
        const double* half = w.box_half + 3 * b;
        const Lanes px = t[0] * x + t[1] * y + t[2] * z + t[9];
        const Lanes py = t[3] * x + t[4] * y + t[5] * z + t[10];
        const Lanes pz = t[6] * x + t[7] * y + t[8] * z + t[11];
        const Lanes ox = lanesMax(lanesAbs(px) - half[0], splat(0.0));
        const Lanes oy = lanesMax(lanesAbs(py) - half[1], splat(0.0));
        const Lanes oz = lanesMax(lanesAbs(pz) - half[2], splat(0.0));
        flags |= verdict(ox * ox + oy * oy + oz * oz, in2, out2);
      }
      for (std::size_t b = 0; b < w.balls; ++b) {
        const double* s = w.ball + 4 * b;
        const double reach_in = in + s[3], reach_out = out + s[3];
        const Lanes dx = x - s[0], dy = y - s[1], dz = z - s[2];
        flags |=
            verdict(dx * dx + dy * dy + dz * dz, splat(reach_in > 0.0 ? reach_in * reach_in : -1.0),
                    splat(reach_out * reach_out));
      }
      for (std::size_t c = 0; c < w.cylinders; ++c) {
        const double* t = w.cylinder_pose + 12 * c;
        const double radius = w.cylinder[2 * c], half = w.cylinder[2 * c + 1];
        const Lanes px = t[0] * x + t[1] * y + t[2] * z + t[9];
        const Lanes py = t[3] * x + t[4] * y + t[5] * z + t[10];
        const Lanes pz = t[6] * x + t[7] * y + t[8] * z + t[11];
        const Lanes axial = lanesMax(lanesAbs(pz) - half, splat(0.0));
        Lanes rho2 = px * px + py * py;
        Lanes rho;
        for (std::size_t l = 0; l < W; ++l) rho[l] = __builtin_sqrt(rho2[l]);
        const Lanes radial = lanesMax(rho - radius, splat(0.0));
        flags |= verdict(radial * radial + axial * axial, in2, out2);
      }
      Mask near = {};
      for (std::size_t k = 0; k < w.meshes; ++k) {
        const double* box = w.mesh_box + 6 * k;
        const Lanes ox = lanesMax(lanesMax(box[0] - x, x - box[3]), splat(0.0));
        const Lanes oy = lanesMax(lanesMax(box[1] - y, y - box[4]), splat(0.0));
        const Lanes oz = lanesMax(lanesMax(box[2] - z, z - box[5]), splat(0.0));
        near |= (ox * ox + oy * oy + oz * oz < out2) & static_cast<long long>(kNearMesh);
      }
      flags |= near;
    }
    storeFlags(flags, job.flags + c);
    if (job.near_mesh)
      for (std::size_t l = 0; l < W; ++l)
        job.near_mesh[at + l] = static_cast<std::uint8_t>(flags[l] & kNearMesh);
  }
}

// Lanes [c, c + W) of every pair.
inline void pairChunk(const PairJob& job, std::size_t c) {
  const double m = job.margin;
  Mask flags = {};
  for (std::size_t k = 0; k < job.count; ++k) {
    const std::uint32_t a = job.ends[2 * k], b = job.ends[2 * k + 1];
    const double reach = job.r[a] + job.r[b];
    const double in = reach - m, out = reach + m;
    const Lanes dx = load(job.x + a * L + c) - load(job.x + b * L + c);
    const Lanes dy = load(job.y + a * L + c) - load(job.y + b * L + c);
    const Lanes dz = load(job.z + a * L + c) - load(job.z + b * L + c);
    flags |=
        verdict(dx * dx + dy * dy + dz * dz, splat(in > 0.0 ? in * in : -1.0), splat(out * out));
  }
  storeFlags(flags, job.flags + c);
}

}  // namespace

namespace PRIVMAP_LANE_NAMESPACE {

void fkLanes(const FkJob& job) noexcept {
  alignas(64) double lr[9 * L], lt[3 * L];
  for (std::size_t n = 0; n < job.joint_count; ++n) {
    const LaneJoint& j = job.joints[n];
    localTransforms(j, job, lr, lt);
    const double* __restrict p = job.poses + j.parent_slot * kPoseEntries * L;
    double* __restrict x = job.poses + j.slot * kPoseEntries * L;
    for (int r = 0; r < 3; ++r) {
      const double* __restrict u0 = p + (r * 3) * L;
      const double* __restrict u1 = p + (r * 3 + 1) * L;
      const double* __restrict u2 = p + (r * 3 + 2) * L;
      for (int c = 0; c < 3; ++c) {
        double* __restrict out = x + (r * 3 + c) * L;
        PRIVMAP_LANE_LOOP for (std::size_t l = 0; l < L; ++l) {
          out[l] =
              dot3(r, u0[l], u1[l], u2[l], lr[c * L + l], lr[(3 + c) * L + l], lr[(6 + c) * L + l]);
        }
      }
      double* __restrict out = x + (9 + r) * L;
      const double* __restrict ut = p + (9 + r) * L;
      PRIVMAP_LANE_LOOP for (std::size_t l = 0; l < L; ++l) {
        out[l] = dot3(r, u0[l], u1[l], u2[l], lt[l], lt[L + l], lt[2 * L + l]) + ut[l];
      }
    }
  }
}

void placeLanes(const PlaceJob& job) noexcept {
  for (std::size_t i = 0; i < job.count; ++i) {
    const double* __restrict p = job.poses + job.slot[i] * kPoseEntries * L;
    const double cx = job.cx[i], cy = job.cy[i], cz = job.cz[i];
    double* __restrict x = job.x + i * L;
    double* __restrict y = job.y + i * L;
    double* __restrict z = job.z + i * L;
    PRIVMAP_LANE_LOOP for (std::size_t l = 0; l < L; ++l) {
      x[l] = p[0 * L + l] * cx + p[1 * L + l] * cy + p[2 * L + l] * cz + p[9 * L + l];
      y[l] = p[3 * L + l] * cx + p[4 * L + l] * cy + p[5 * L + l] * cz + p[10 * L + l];
      z[l] = p[6 * L + l] * cx + p[7 * L + l] * cy + p[8 * L + l] * cz + p[11 * L + l];
    }
  }
}

void obstacleLanes(const WorldJob& w, const ObstacleJob& job) noexcept {
  const double m = w.margin;
  for (std::size_t i = 0; i < job.count; ++i) {
    for (std::size_t c = 0; c < L; c += W) obstacleChunk(w, job, m, i, c);
  }
}

void pairLanes(const PairJob& job) noexcept {
  for (std::size_t c = 0; c < L; c += W) pairChunk(job, c);
}

}  // namespace PRIVMAP_LANE_NAMESPACE

#undef PRIVMAP_LANE_LOOP
