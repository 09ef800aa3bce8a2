#include "privmap/kernels/lane_collision.hpp"

#include <algorithm>
#include <stdexcept>

#include "lanes/lane_dispatch.hpp"

namespace privmap::kernels {

namespace {

/// Spheres in their links' frames as the lane loops read them.
struct SphereArrays {
  std::vector<std::uint32_t> slot;
  std::vector<double> cx, cy, cz, r;
  std::vector<std::uint8_t> check_floor;

  SphereArrays(const LinkSpheres& s, const std::vector<std::uint8_t>& floor) : check_floor(floor) {
    for (std::size_t i = 0; i < s.size(); ++i) {
      slot.push_back(static_cast<std::uint32_t>(s.link[i]));
      cx.push_back(s.center[i].x());
      cy.push_back(s.center[i].y());
      cz.push_back(s.center[i].z());
      r.push_back(s.radius[i]);
    }
  }
  detail::PlaceJob place(std::size_t first, std::size_t count, const double* poses, double* x,
                         double* y, double* z) const noexcept {
    return {
        slot.data() + first, cx.data() + first,  cy.data() + first, cz.data() + first, count, poses,
        x + first * kLanes,  y + first * kLanes, z + first * kLanes};
  }
};

void appendWorldToLocal(const Eigen::Isometry3d& t, std::vector<double>& out) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out.push_back(t.linear()(r, c));
  for (int r = 0; r < 3; ++r) out.push_back(t.translation()[r]);
}

/// The lanes' verdicts from their kHit and kUnsure bits; whether some lane is invalid.
bool finish(const std::uint8_t* bits, LaneVerdict* verdicts) noexcept {
  bool any_invalid = false;
  for (std::size_t k = 0; k < kLanes; ++k) {
    const bool hit = bits[k] & detail::kHit;
    any_invalid |= hit;
    if (verdicts)
      verdicts[k] = hit                         ? LaneVerdict::Invalid
                    : bits[k] & detail::kUnsure ? LaneVerdict::Unsure
                                                : LaneVerdict::Valid;
  }
  return any_invalid;
}

bool anySet(const std::uint8_t* flags) noexcept {
  std::uint8_t any = 0;
  for (std::size_t k = 0; k < kLanes; ++k) any |= flags[k];
  return any != 0;
}

}  // namespace

struct LaneCollision::Impl {
  LaneCollisionLayout layout;
  std::shared_ptr<const CollisionWorld> world;
  SphereArrays spheres, bounds;
  std::vector<std::uint32_t> pair_ends;  ///< layout.pairs as a, b, a, b, ...
  std::vector<double> box_pose, box_half, balls, cylinder_pose, cylinders, mesh_boxes;
  detail::WorldJob world_job{};

  static std::vector<std::uint8_t> floorFlags(const LaneCollisionLayout& l, bool per_sphere) {
    std::vector<std::uint8_t> f(per_sphere ? l.spheres.size() : l.ranges.size(), 1);
    for (std::size_t i = 0; i < l.ranges.size(); ++i) {
      const auto& r = l.ranges[i];
      if (!per_sphere)
        f[i] = r.check_floor;
      else
        for (std::uint32_t s = r.begin; s < r.end; ++s) f[s] = r.check_floor;
    }
    return f;
  }

  Impl(LaneCollisionLayout l, std::shared_ptr<const CollisionWorld> w)
      : layout(std::move(l)),
        world(std::move(w)),
        spheres(layout.spheres, floorFlags(layout, true)),
        bounds(layout.bounds, floorFlags(layout, false)) {
    for (const SpherePair& p : layout.pairs) pair_ends.insert(pair_ends.end(), {p.a, p.b});
    for (const Box& b : world->boxes) {
      appendWorldToLocal(b.world_to_local, box_pose);
      for (int k = 0; k < 3; ++k) box_half.push_back(b.half_extents[k]);
    }
    for (const Ball& b : world->balls)
      balls.insert(balls.end(), {b.center.x(), b.center.y(), b.center.z(), b.radius});
    for (const Cylinder& c : world->cylinders) {
      appendWorldToLocal(c.world_to_local, cylinder_pose);
      cylinders.insert(cylinders.end(), {c.radius, c.half_length});
    }
    const std::size_t meshes = world->meshes ? world->meshes->meshCount() : 0;
    for (std::size_t m = 0; m < meshes; ++m) {
      const auto box = world->meshes->meshBounds(m);
      mesh_boxes.insert(mesh_boxes.end(), box.begin(), box.end());
    }
    world_job = {kLaneMargin,
                 world->floor_height.has_value(),
                 world->floor_height.value_or(0.0),
                 world->boxes.size(),
                 box_pose.data(),
                 box_half.data(),
                 world->balls.size(),
                 balls.data(),
                 world->cylinders.size(),
                 cylinder_pose.data(),
                 cylinders.data(),
                 meshes,
                 mesh_boxes.data()};
  }

  /// Places range i's spheres once per call.
  void place(std::uint32_t i, Workspace& ws, const detail::LaneLoops& loops) const noexcept {
    if (ws.placed[i] == ws.call) return;
    ws.placed[i] = ws.call;
    const auto& r = layout.ranges[i];
    loops.place(spheres.place(r.begin, r.end - r.begin, ws.fk.poses.data(), ws.sphere_x.data(),
                              ws.sphere_y.data(), ws.sphere_z.data()));
  }

  /// The exact mesh question for a sphere inside a mesh's widened box, asked with the radius
  /// widened and narrowed by the margin.
  std::uint8_t meshVerdict(const Workspace& ws, std::uint32_t s, std::size_t lane) const noexcept {
    const std::size_t at = s * kLanes + lane;
    const Eigen::Vector3d c(ws.sphere_x[at], ws.sphere_y[at], ws.sphere_z[at]);
    const double r = spheres.r[s];
    if (world->meshes->meshOverlappingSphere(c, r + kLaneMargin) < 0) return detail::kClear;
    if (r > kLaneMargin && world->meshes->meshOverlappingSphere(c, r - kLaneMargin) >= 0)
      return detail::kHit;
    return detail::kUnsure;
  }
};

LaneCollision::LaneCollision(const KinematicTree& tree, std::span<const double> fixed,
                             std::span<const std::int32_t> lane_variables,
                             LaneCollisionLayout layout,
                             std::shared_ptr<const CollisionWorld> world)
    : kinematics_(tree, fixed, lane_variables) {
  if (!world) throw std::invalid_argument("LaneCollision: null world");
  const std::size_t links = tree.linkCount();
  for (const auto& r : layout.ranges)
    if (r.begin > r.end || r.end > layout.spheres.size())
      throw std::invalid_argument("LaneCollision: a sphere range is out of bounds");
  if (layout.bounds.size() != layout.ranges.size())
    throw std::invalid_argument("LaneCollision: one bounding sphere per range is needed");
  for (const std::int32_t l : layout.spheres.link)
    if (l < 0 || static_cast<std::size_t>(l) >= links)
      throw std::invalid_argument("LaneCollision: a sphere's link is out of range");
  for (const std::uint32_t m : layout.moving)
    if (m >= layout.ranges.size()) throw std::invalid_argument("LaneCollision: bad moving range");
  for (const auto& p : layout.range_pairs)
    if (p.a >= layout.ranges.size() || p.b >= layout.ranges.size() || p.pair_begin > p.pair_end ||
        p.pair_end > layout.pairs.size())
      throw std::invalid_argument("LaneCollision: a range pair is out of bounds");
  for (const auto& p : layout.range_pairs) {
    const auto &a = layout.ranges[p.a], &b = layout.ranges[p.b];
    bool product = p.pair_end - p.pair_begin == std::size_t{a.end - a.begin} * (b.end - b.begin);
    for (std::uint32_t k = p.pair_begin; product && k < p.pair_end; ++k) {
      const std::uint32_t i = (k - p.pair_begin) / (b.end - b.begin);
      const std::uint32_t j = (k - p.pair_begin) % (b.end - b.begin);
      product = layout.pairs[k].a == a.begin + i && layout.pairs[k].b == b.begin + j;
    }
    if (!product)
      throw std::invalid_argument(
          "LaneCollision: a range pair's sphere pairs must be every sphere of a with every "
          "sphere of b, a-major");
  }
  impl_ = std::make_unique<Impl>(std::move(layout), std::move(world));
}

LaneCollision::~LaneCollision() = default;
LaneCollision::LaneCollision(LaneCollision&&) noexcept = default;

LaneCollision::Workspace LaneCollision::makeWorkspace() const {
  const auto& l = impl_->layout;
  Workspace ws;
  ws.fk = kinematics_.makeWorkspace();
  ws.bound_x.resize(l.ranges.size() * kLanes);
  ws.bound_y.resize(l.ranges.size() * kLanes);
  ws.bound_z.resize(l.ranges.size() * kLanes);
  ws.sphere_x.resize(l.spheres.size() * kLanes);
  ws.sphere_y.resize(l.spheres.size() * kLanes);
  ws.sphere_z.resize(l.spheres.size() * kLanes);
  ws.near_mesh.resize(l.spheres.size() * kLanes);
  ws.placed.assign(l.ranges.size(), 0);
  ws.cull.resize(3 * 2 * kLanes);
  return ws;
}

bool LaneCollision::classify(const double* q, Workspace& ws, LaneVerdict* verdicts,
                             bool stop_at_invalid) const noexcept {
  const Impl& m = *impl_;
  const auto& layout = m.layout;
  const detail::LaneLoops loops = detail::laneLoops();
  if (++ws.call == 0) {  // the counter wrapped: forget which ranges were placed
    std::fill(ws.placed.begin(), ws.placed.end(), 0);
    ws.call = 1;
  }
  kinematics_.compute(q, ws.fk);
  loops.place(m.bounds.place(0, layout.ranges.size(), ws.fk.poses.data(), ws.bound_x.data(),
                             ws.bound_y.data(), ws.bound_z.data()));

  std::uint8_t verdict[kLanes] = {};  // kHit and kUnsure bits per lane
  // Merges a group's flags into the lanes where its bound was not clear; true when the caller
  // may stop: some lane is invalid and stop_at_invalid, or every lane is invalid.
  auto merge = [&](const std::uint8_t* mask, const std::uint8_t* flags) {
    std::uint8_t any = 0, all = detail::kHit;
    for (std::size_t k = 0; k < kLanes; ++k) {
      if (mask[k]) verdict[k] |= flags[k] & (detail::kHit | detail::kUnsure);
      any |= verdict[k] & detail::kHit;
      all &= verdict[k];
    }
    return stop_at_invalid ? any != 0 : all != 0;
  };

  // The world: a link's spheres only in the lanes where its bounding sphere is not clear.
  for (const std::uint32_t i : layout.moving) {
    std::uint8_t bound[kLanes] = {};
    loops.obstacles(m.world_job, {ws.bound_x.data() + i * kLanes, ws.bound_y.data() + i * kLanes,
                                  ws.bound_z.data() + i * kLanes, m.bounds.r.data() + i,
                                  m.bounds.check_floor.data() + i, 1, bound, nullptr});
    if (!anySet(bound)) continue;
    m.place(i, ws, loops);
    const auto& r = layout.ranges[i];
    std::uint8_t flags[kLanes] = {};
    const std::size_t at = r.begin * kLanes;
    loops.obstacles(m.world_job,
                    {ws.sphere_x.data() + at, ws.sphere_y.data() + at, ws.sphere_z.data() + at,
                     m.spheres.r.data() + r.begin, m.spheres.check_floor.data() + r.begin,
                     r.end - r.begin, flags, ws.near_mesh.data() + at});
    for (std::uint32_t s = r.begin; s < r.end; ++s) {
      for (std::size_t k = 0; k < kLanes; ++k)
        if (ws.near_mesh[s * kLanes + k] && bound[k]) flags[k] |= m.meshVerdict(ws, s, k);
    }
    if (merge(bound, flags)) return finish(verdict, verdicts);
  }

  // Self-collision: a pair's spheres only in the lanes where the bounding spheres meet.
  for (const auto& p : layout.range_pairs) {
    std::uint8_t bound[kLanes] = {};
    const std::uint32_t ends[2] = {p.a, p.b};
    loops.pairs({ws.bound_x.data(), ws.bound_y.data(), ws.bound_z.data(), m.bounds.r.data(), ends,
                 1, kLaneMargin, bound});
    if (!anySet(bound)) continue;
    m.place(p.a, ws, loops);
    m.place(p.b, ws, loops);
    // Each sphere of a against b's bounding sphere first: most spheres of two nearby links
    // are far from the other link, and their row of pairs is skipped.
    const auto& ra = layout.ranges[p.a];
    const std::uint32_t row = layout.ranges[p.b].end - layout.ranges[p.b].begin;
    double* cx = ws.cull.data();
    double* cy = cx + 2 * kLanes;
    double* cz = cy + 2 * kLanes;
    for (std::size_t k = 0; k < kLanes; ++k) {
      cx[kLanes + k] = ws.bound_x[p.b * kLanes + k];
      cy[kLanes + k] = ws.bound_y[p.b * kLanes + k];
      cz[kLanes + k] = ws.bound_z[p.b * kLanes + k];
    }
    for (std::uint32_t i = ra.begin; i < ra.end; ++i) {
      for (std::size_t k = 0; k < kLanes; ++k) {
        cx[k] = ws.sphere_x[i * kLanes + k];
        cy[k] = ws.sphere_y[i * kLanes + k];
        cz[k] = ws.sphere_z[i * kLanes + k];
      }
      const double radii[2] = {m.spheres.r[i], m.bounds.r[p.b]};
      static constexpr std::uint32_t kSphereAndBound[2] = {0, 1};
      std::uint8_t near[kLanes] = {};
      loops.pairs({cx, cy, cz, radii, kSphereAndBound, 1, kLaneMargin, near});
      for (std::size_t k = 0; k < kLanes; ++k) near[k] &= bound[k] != 0;
      if (!anySet(near)) continue;
      std::uint8_t flags[kLanes] = {};
      const std::size_t first = p.pair_begin + std::size_t{i - ra.begin} * row;
      loops.pairs({ws.sphere_x.data(), ws.sphere_y.data(), ws.sphere_z.data(), m.spheres.r.data(),
                   m.pair_ends.data() + 2 * first, row, kLaneMargin, flags});
      if (merge(near, flags)) return finish(verdict, verdicts);
    }
  }
  return finish(verdict, verdicts);
}

}  // namespace privmap::kernels
