#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

#include "lanes/lane_dispatch.hpp"
#include "privmap/kernels/lane_collision.hpp"
#include "privmap/kernels/lane_environment.hpp"

namespace privmap::kernels {

namespace detail {

namespace {

LaneIsa initialIsa() noexcept {
  const char* env = std::getenv("PRIVMAP_LANES");
  if (env && std::strcmp(env, "portable") == 0) return LaneIsa::Portable;
  if (env && std::strcmp(env, "off") == 0) return LaneIsa::Off;
  return cpuHasAvx512F() ? LaneIsa::Avx512 : LaneIsa::Portable;
}

std::atomic<LaneIsa>& isaChoice() noexcept {
  static std::atomic<LaneIsa> isa{initialIsa()};
  return isa;
}

}  // namespace

LaneLoops laneLoops() noexcept {
#if PRIVMAP_LANES_AVX512
  if (laneIsa() == LaneIsa::Avx512) {
    return {lanes_avx512::fkLanes, lanes_avx512::placeLanes, lanes_avx512::obstacleLanes,
            lanes_avx512::pairLanes};
  }
#endif
  return {lanes_portable::fkLanes, lanes_portable::placeLanes, lanes_portable::obstacleLanes,
          lanes_portable::pairLanes};
}

}  // namespace detail

bool cpuHasAvx512F() noexcept {
#if PRIVMAP_LANES_AVX512
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx512f");
#else
  return false;
#endif
}

LaneIsa laneIsa() noexcept { return detail::isaChoice().load(std::memory_order_relaxed); }

std::string laneIsaEnvironmentProblem() {
  const char* env = std::getenv("PRIVMAP_LANES");
  const std::string value = env ? env : "";
  if (value.empty() || value == "portable" || value == "off") return {};
  if (value != "avx512")
    return "PRIVMAP_LANES: must be avx512, portable or off, found '" + value + "'";
  if (!cpuHasAvx512F()) return "PRIVMAP_LANES: avx512 asked for, but this CPU has no AVX-512F";
  return {};
}

void setLaneIsa(LaneIsa isa) {
  if (isa == LaneIsa::Avx512 && !cpuHasAvx512F())
    throw std::invalid_argument("setLaneIsa: this CPU has no AVX-512F");
  detail::isaChoice().store(isa, std::memory_order_relaxed);
}

const char* laneIsaName(LaneIsa isa) noexcept {
  return isa == LaneIsa::Avx512 ? "avx512" : isa == LaneIsa::Portable ? "portable" : "off";
}

struct LaneKinematics::Impl {
  std::vector<detail::LaneJoint> joints;  ///< the links the lanes move, in tree order
  std::vector<double> fixed_q, fixed_sin, fixed_cos;
  std::vector<Eigen::Isometry3d> fixed_poses;  ///< scalar FK of the fixed configuration
  std::vector<std::uint8_t> revolute_lane;     ///< per lane variable: some revolute joint uses it
  std::size_t links = 0;
};

namespace {

void toLayout(const Eigen::Isometry3d& t, double* out) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out[r * 3 + c] = t.linear()(r, c);
    out[9 + r] = t.translation()[r];
  }
}

int coordinateAxis(const Eigen::Vector3d& a) noexcept {
  for (int k = 0; k < 3; ++k)
    if (a[(k + 1) % 3] == 0.0 && a[(k + 2) % 3] == 0.0) return k;
  return -1;
}

}  // namespace

LaneKinematics::LaneKinematics(const KinematicTree& tree, std::span<const double> fixed,
                               std::span<const std::int32_t> lane_variables,
                               std::span<const std::int32_t> wanted_links)
    : impl_(std::make_unique<Impl>()),
      lane_variables_(lane_variables.begin(), lane_variables.end()) {
  const std::size_t n = tree.linkCount(), vars = tree.variable_count;
  if (fixed.size() != vars)
    throw std::invalid_argument("LaneKinematics: the fixed configuration has " +
                                std::to_string(fixed.size()) + " values, the tree " +
                                std::to_string(vars));
  std::vector<std::int32_t> lane_slot(vars, -1);
  for (std::size_t i = 0; i < lane_variables.size(); ++i) {
    const std::int32_t v = lane_variables[i];
    if (v < 0 || static_cast<std::size_t>(v) >= vars)
      throw std::invalid_argument("LaneKinematics: lane variable " + std::to_string(v) +
                                  " is out of range");
    lane_slot[v] = static_cast<std::int32_t>(i);
  }
  std::vector<bool> wanted(n, wanted_links.empty());
  for (const std::int32_t l : wanted_links) {
    if (l < 0 || static_cast<std::size_t>(l) >= n)
      throw std::invalid_argument("LaneKinematics: link " + std::to_string(l) + " is out of range");
    for (std::int32_t a = l; a >= 0 && !wanted[a]; a = tree.parent[a]) wanted[a] = true;
  }

  Impl& m = *impl_;
  m.links = n;
  m.fixed_q.assign(fixed.begin(), fixed.end());
  m.fixed_poses.resize(n);
  forwardKinematics(tree, fixed.data(), m.fixed_poses.data());
  m.fixed_sin.resize(vars);
  m.fixed_cos.resize(vars);
  for (std::size_t v = 0; v < vars; ++v) {
    m.fixed_sin[v] = std::sin(fixed[v]);  // as forwardKinematics evaluates them
    m.fixed_cos[v] = std::cos(fixed[v]);
  }
  m.revolute_lane.assign(lane_variables.size(), 0);
  std::vector<bool> moves(n, false);
  for (std::size_t i = 1; i < n; ++i) {
    const std::int32_t v = tree.variable[i];
    moves[i] = moves[tree.parent[i]] || (v >= 0 && lane_slot[v] >= 0);
    if (!moves[i] || !wanted[i]) continue;
    detail::LaneJoint j{};
    j.slot = static_cast<std::uint32_t>(i);
    j.parent_slot = static_cast<std::uint32_t>(tree.parent[i]);
    j.kind = tree.kind[i] == JointKind::Revolute    ? detail::LaneJointKind::Revolute
             : tree.kind[i] == JointKind::Prismatic ? detail::LaneJointKind::Prismatic
                                                    : detail::LaneJointKind::Fixed;
    j.variable = v;
    toLayout(tree.joint_origin[i], j.origin);
    for (int k = 0; k < 3; ++k) j.axis[k] = tree.axis[i][k];
    const int k = coordinateAxis(tree.axis[i]);
    j.coordinate_axis = static_cast<std::int8_t>(k);
    j.axis_sign = k >= 0 && tree.axis[i][k] > 0.0 ? 1.0 : -1.0;
    if (j.kind == detail::LaneJointKind::Revolute && v >= 0 && lane_slot[v] >= 0)
      m.revolute_lane[lane_slot[v]] = 1;
    m.joints.push_back(j);
  }
}

LaneKinematics::~LaneKinematics() = default;
LaneKinematics::LaneKinematics(LaneKinematics&&) noexcept = default;

std::size_t LaneKinematics::movingLinkCount() const noexcept { return impl_->joints.size(); }

LaneKinematics::Workspace LaneKinematics::makeWorkspace() const {
  const Impl& m = *impl_;
  Workspace ws;
  const std::size_t vars = m.fixed_q.size();
  ws.q.resize(vars * kLanes);
  ws.sin_q.resize(vars * kLanes);
  ws.cos_q.resize(vars * kLanes);
  for (std::size_t v = 0; v < vars; ++v) {
    for (std::size_t k = 0; k < kLanes; ++k) {
      ws.q[v * kLanes + k] = m.fixed_q[v];
      ws.sin_q[v * kLanes + k] = m.fixed_sin[v];
      ws.cos_q[v * kLanes + k] = m.fixed_cos[v];
    }
  }
  ws.poses.resize(m.links * detail::kPoseEntries * kLanes);
  for (std::size_t i = 0; i < m.links; ++i) {
    double entries[detail::kPoseEntries];
    toLayout(m.fixed_poses[i], entries);
    for (std::size_t e = 0; e < detail::kPoseEntries; ++e)
      for (std::size_t k = 0; k < kLanes; ++k)
        ws.poses[(i * detail::kPoseEntries + e) * kLanes + k] = entries[e];
  }
  return ws;
}

void LaneKinematics::compute(const double* q, Workspace& ws) const noexcept {
  const Impl& m = *impl_;
  for (std::size_t i = 0; i < lane_variables_.size(); ++i) {
    const std::size_t row = static_cast<std::size_t>(lane_variables_[i]) * kLanes;
    for (std::size_t k = 0; k < kLanes; ++k) {
      const double angle = q[i * kLanes + k];
      ws.q[row + k] = angle;
      if (!m.revolute_lane[i]) continue;
      ws.sin_q[row + k] = std::sin(angle);  // libm, as forwardKinematics: the same bits
      ws.cos_q[row + k] = std::cos(angle);
    }
  }
  const detail::FkJob job{m.joints.data(), m.joints.size(), ws.q.data(),
                          ws.sin_q.data(), ws.cos_q.data(), ws.poses.data()};
  detail::laneLoops().fk(job);
}

Eigen::Isometry3d LaneKinematics::pose(const Workspace& ws, std::int32_t link,
                                       std::size_t lane) noexcept {
  const double* p =
      ws.poses.data() + static_cast<std::size_t>(link) * detail::kPoseEntries * kLanes;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) t.linear()(r, c) = p[(r * 3 + c) * kLanes + lane];
    t.translation()[r] = p[(9 + r) * kLanes + lane];
  }
  return t;
}

}  // namespace privmap::kernels
