#include "privmap/bench/bench_checker.hpp"

#include <ctime>
#include <random>
#include <vector>

#include "bench_cases.hpp"
#include "privmap/kernels/lane_collision.hpp"
#include "privmap/roadmap/motion_validation.hpp"
#include "privmap/roadmap/state_space.hpp"
#include "privmap/scenes/data_dir.hpp"
#include "privmap/scenes/loaded_scene.hpp"

namespace privmap::batch {

namespace {

using nlohmann::json;

double threadSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// Uniform states of the group, one after another.
std::vector<double> uniformStates(const roadmap::PlanningGroup& g, std::size_t n,
                                  std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> out(n * g.dimension());
  for (std::size_t s = 0; s < n; ++s)
    for (std::size_t i = 0; i < g.dimension(); ++i)
      out[s * g.dimension() + i] = g.lower[i] + (g.upper[i] - g.lower[i]) * u(rng);
  return out;
}

/// Motions as (start, end) pairs of valid states, 0.1 to 1.0 long (roadmap edges' lengths).
std::vector<double> validMotions(const roadmap::ConfigurationChecker& c, std::size_t n,
                                 std::mt19937_64& rng) {
  const std::size_t d = c.group().dimension();
  auto ws = c.makeWorkspace();
  std::uniform_real_distribution<double> length(0.1, 1.0);
  std::vector<double> out, a, b(d), end(d);
  out.reserve(2 * n * d);
  while (out.size() < 2 * n * d) {
    a = uniformStates(c.group(), 1, rng);
    if (!c.isValid(a, ws)) continue;
    const std::vector<double> far = uniformStates(c.group(), 1, rng);
    const double t = length(rng) / std::max(1e-9, roadmap::euclideanDistance(a, far));
    roadmap::interpolate(a, far, std::min(1.0, t), end);
    if (!c.isValid(end, ws)) continue;
    out.insert(out.end(), a.begin(), a.end());
    out.insert(out.end(), end.begin(), end.end());
  }
  return out;
}

struct Pass {
  double state_seconds = 0.0, motion_seconds = 0.0;
  std::vector<std::uint8_t> states, motions;
  std::uint64_t motion_states = 0;
};

Pass runPass(const roadmap::ConfigurationChecker& c, const std::vector<double>& states,
             const std::vector<double>& motions, kernels::LaneIsa isa) {
  kernels::setLaneIsa(isa);
  const std::size_t d = c.group().dimension();
  Pass p;
  const std::size_t n = states.size() / d;
  p.states.resize(n);
  auto bws = c.makeBatchWorkspace();
  double t = threadSeconds();
  for (std::size_t s = 0; s < n; s += kernels::kLanes) {
    const std::size_t count = std::min(kernels::kLanes, n - s);
    c.checkBatch({states.data() + s * d, count * d}, count, bws, p.states.data() + s);
  }
  p.state_seconds = threadSeconds() - t;
  const std::size_t m = motions.size() / (2 * d);
  p.motions.resize(m);
  roadmap::MotionWorkspace mws(c);
  t = threadSeconds();
  for (std::size_t k = 0; k < m; ++k) {
    const double* a = motions.data() + 2 * k * d;
    p.motions[k] =
        roadmap::motionValid(c, mws, {a, d}, {a + d, d}, roadmap::kDefaultMotionResolution);
  }
  p.motion_seconds = threadSeconds() - t;
  p.motion_states = mws.states_checked;
  return p;
}

double fraction(const std::vector<std::uint8_t>& v) {
  std::size_t n = 0;
  for (const auto x : v) n += x;
  return static_cast<double>(n) / static_cast<double>(std::max<std::size_t>(1, v.size()));
}

}  // namespace

json benchChecker(bool quick) {
  const kernels::LaneIsa before = kernels::laneIsa();
  json out = json::object();
  for (const BenchCase& c : kGroupCases) {
    const scenes::LoadedScene scene = scenes::LoadedScene::load(scenes::dataDirectory() / c.scene);
    const auto checker = scene.checker(c.group);
    std::mt19937_64 rng(23);
    const std::vector<double> states =
        uniformStates(checker.group(), quick ? 20'000 : 1'000'000, rng);
    const std::vector<double> motions = validMotions(checker, quick ? 2'000 : 100'000, rng);

    const Pass scalar = runPass(checker, states, motions, kernels::LaneIsa::Off);
    const double n = static_cast<double>(scalar.states.size());
    json entry = {{"scene", c.scene},
                  {"states", scalar.states.size()},
                  {"motions", scalar.motions.size()},
                  {"valid_state_fraction", fraction(scalar.states)},
                  {"valid_motion_fraction", fraction(scalar.motions)},
                  {"scalar",
                   {{"states_per_second", n / scalar.state_seconds},
                    {"motions_per_second",
                     static_cast<double>(scalar.motions.size()) / scalar.motion_seconds},
                    {"motion_states_checked", scalar.motion_states}}}};
    std::vector<kernels::LaneIsa> isas{kernels::LaneIsa::Portable};
    if (kernels::cpuHasAvx512F()) isas.push_back(kernels::LaneIsa::Avx512);
    for (const kernels::LaneIsa isa : isas) {
      const Pass p = runPass(checker, states, motions, isa);
      entry[kernels::laneIsaName(isa)] = {
          {"states_per_second", n / p.state_seconds},
          {"motions_per_second", static_cast<double>(p.motions.size()) / p.motion_seconds},
          {"motion_states_checked", p.motion_states},
          {"speedup_states_over_scalar", scalar.state_seconds / p.state_seconds},
          {"speedup_motions_over_scalar", scalar.motion_seconds / p.motion_seconds},
          {"identical_state_verdicts", p.states == scalar.states},
          {"identical_motion_verdicts", p.motions == scalar.motions}};
    }
    out[c.group] = std::move(entry);
  }
  kernels::setLaneIsa(before);
  return out;
}

}  // namespace privmap::batch
