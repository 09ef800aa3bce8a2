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

#define PRIVMAP_LANE_LOOP _Pragma("GCC unroll 1") _Pragma("GCC ivdep")

namespace {

constexpr std::size_t L = kLaneCount;

inline double laneMax(double a, double b) { return a > b ? a : b; }
inline double laneAbs(double a) { return a < 0.0 ? -a : a; }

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
          out[l] = dot3(r, u0[l], u1[l], u2[l], lr[c * L + l], lr[(3 + c) * L + l],
                        lr[(6 + c) * L + l]);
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
    const double* __restrict x = job.x + i * L;
    const double* __restrict y = job.y + i * L;
    const double* __restrict z = job.z + i * L;
    const double r = job.r[i];
    const double in = r - m, out = r + m;
    const double in2 = in > 0.0 ? in * in : -1.0;  // no hit can be sure within the margin
    const double out2 = out * out;
    const bool solid = r > 0.0;  // a point never overlaps a box, ball, cylinder or mesh
    std::uint64_t flags[L] = {};
    if (w.has_floor && job.check_floor[i]) {
      const double h = w.floor_height;
      PRIVMAP_LANE_LOOP for (std::size_t l = 0; l < L; ++l) {
        const double above = z[l] - h;
        flags[l] |= above < in ? kHit : (above < out ? kUnsure : kClear);
      }
    }
    if (solid) {
      for (std::size_t b = 0; b < w.boxes; ++b) {
        const double* t = w.box_pose + 12 * b;
        const double* half = w.box_half + 3 * b;
        PRIVMAP_LANE_LOOP for (std::size_t l = 0; l < L; ++l) {
          const double px = t[0] * x[l] + t[1] * y[l] + t[2] * z[l] + t[9];
          const double py = t[3] * x[l] + t[4] * y[l] + t[5] * z[l] + t[10];
          const double pz = t[6] * x[l] + t[7] * y[l] + t[8] * z[l] + t[11];
          const double ox = laneMax(laneAbs(px) - half[0], 0.0);
          const double oy = laneMax(laneAbs(py) - half[1], 0.0);
          const double oz = laneMax(laneAbs(pz) - half[2], 0.0);
          const double d2 = ox * ox + oy * oy + oz * oz;
          flags[l] |= d2 < in2 ? kHit : (d2 < out2 ? kUnsure : kClear);
        }
      }
      for (std::size_t b = 0; b < w.balls; ++b) {
        const double* s = w.ball + 4 * b;
        const double reach_in = in + s[3], reach_out = out + s[3];
        const double hit2 = reach_in > 0.0 ? reach_in * reach_in : -1.0;
        const double near2 = reach_out * reach_out;
        PRIVMAP_LANE_LOOP for (std::size_t l = 0; l < L; ++l) {
          const double dx = x[l] - s[0], dy = y[l] - s[1], dz = z[l] - s[2];
          const double d2 = dx * dx + dy * dy + dz * dz;
          flags[l] |= d2 < hit2 ? kHit : (d2 < near2 ? kUnsure : kClear);
        }
      }
      for (std::size_t c = 0; c < w.cylinders; ++c) {
        const double* t = w.cylinder_pose + 12 * c;
        const double radius = w.cylinder[2 * c], half = w.cylinder[2 * c + 1];
        PRIVMAP_LANE_LOOP for (std::size_t l = 0; l < L; ++l) {
          const double px = t[0] * x[l] + t[1] * y[l] + t[2] * z[l] + t[9];
          const double py = t[3] * x[l] + t[4] * y[l] + t[5] * z[l] + t[10];
          const double pz = t[6] * x[l] + t[7] * y[l] + t[8] * z[l] + t[11];
          const double axial = laneMax(laneAbs(pz) - half, 0.0);
          const double radial = laneMax(__builtin_sqrt(px * px + py * py) - radius, 0.0);
          const double d2 = radial * radial + axial * axial;
          flags[l] |= d2 < in2 ? kHit : (d2 < out2 ? kUnsure : kClear);
        }
      }
      for (std::size_t k = 0; k < w.meshes; ++k) {
        const double* box = w.mesh_box + 6 * k;
        PRIVMAP_LANE_LOOP for (std::size_t l = 0; l < L; ++l) {
          const double ox = laneMax(laneMax(box[0] - x[l], x[l] - box[3]), 0.0);
          const double oy = laneMax(laneMax(box[1] - y[l], y[l] - box[4]), 0.0);
          const double oz = laneMax(laneMax(box[2] - z[l], z[l] - box[5]), 0.0);
          const double d2 = ox * ox + oy * oy + oz * oz;
          flags[l] |= d2 < out2 ? kNearMesh : kClear;
        }
      }
    }
    std::uint8_t* near = job.near_mesh ? job.near_mesh + i * L : nullptr;
    for (std::size_t l = 0; l < L; ++l) {
      job.flags[l] |= flags[l];
      if (near) near[l] = flags[l] & kNearMesh;
    }
  }
}

void pairLanes(const PairJob& job) noexcept {
  const double m = job.margin;
  std::uint64_t flags[L] = {};
  for (std::size_t k = 0; k < job.count; ++k) {
    const std::uint32_t a = job.ends[2 * k], b = job.ends[2 * k + 1];
    const double reach = job.r[a] + job.r[b];
    const double in = reach - m, out = reach + m;
    const double in2 = in > 0.0 ? in * in : -1.0, out2 = out * out;
    const double* __restrict xa = job.x + a * L;
    const double* __restrict ya = job.y + a * L;
    const double* __restrict za = job.z + a * L;
    const double* __restrict xb = job.x + b * L;
    const double* __restrict yb = job.y + b * L;
    const double* __restrict zb = job.z + b * L;
    PRIVMAP_LANE_LOOP for (std::size_t l = 0; l < L; ++l) {
      const double dx = xa[l] - xb[l], dy = ya[l] - yb[l], dz = za[l] - zb[l];
      const double d2 = dx * dx + dy * dy + dz * dz;
      flags[l] |= d2 < in2 ? kHit : (d2 < out2 ? kUnsure : kClear);
    }
  }
  for (std::size_t l = 0; l < L; ++l) job.flags[l] |= flags[l];
}

}  // namespace PRIVMAP_LANE_NAMESPACE

#undef PRIVMAP_LANE_LOOP
