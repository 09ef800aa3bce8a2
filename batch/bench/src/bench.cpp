#include "privmap/bench/bench.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <random>
#include <stdexcept>

#include "bench_cases.hpp"
#include "privmap/bench/bench_checker.hpp"
#include "privmap/bench/bench_crowds.hpp"
#include "privmap/bench/bench_front.hpp"
#include "privmap/bench/bench_label.hpp"
#include "privmap/bench/bench_roadmap.hpp"
#include "privmap/bench/bench_scale.hpp"
#include "privmap/bench/bench_search.hpp"
#include "privmap/bench/bench_sweep.hpp"
#include "privmap/bench/bench_visibility.hpp"
#include "privmap/foundation/stopwatch.hpp"
#include "privmap/foundation/thread_arena.hpp"
#include "privmap/kernels/kinematic_tree.hpp"
#include "privmap/scenes/data_dir.hpp"
#include "privmap/scenes/loaded_scene.hpp"

namespace privmap::batch {

namespace {

using nlohmann::json;

std::vector<std::vector<double>> randomConfigurations(const roadmap::PlanningGroup& g,
                                                      std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::vector<double>> out(n, std::vector<double>(g.dimension()));
  for (auto& q : out)
    for (std::size_t i = 0; i < g.dimension(); ++i)
      q[i] = g.lower[i] + (g.upper[i] - g.lower[i]) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
  return out;
}

/// Repeats `pass` (one pass over all inputs) until `min_seconds` have gone by;
/// returns passes per second.
template <class Pass>
double passesPerSecond(double min_seconds, Pass&& pass) {
  pass();  // warm caches
  std::size_t passes = 0;
  const auto start = Clock::now();
  double elapsed = 0.0;
  do {
    pass();
    ++passes;
    elapsed = secondsSince(start);
  } while (elapsed < min_seconds);
  return static_cast<double>(passes) / elapsed;
}

json benchFk(const BenchOptions& options) {
  json result = json::object();
  const double seconds = options.quick ? 0.05 : 1.0;
  for (const auto& c : kGroupCases) {
    const scenes::LoadedScene s = scenes::LoadedScene::load(scenes::dataDirectory() / c.scene);
    const auto checker = s.checker(c.group);
    const auto configs = randomConfigurations(checker.group(), 4096, 7);
    auto ws = checker.makeWorkspace();
    double sink = 0.0;
    const double rate = passesPerSecond(seconds, [&] {
      for (const auto& q : configs) {
        checker.toFull(q, ws.full);
        kernels::forwardKinematics(s.scene.robot->tree(), ws.full.data(), ws.link_poses.data());
        sink += ws.link_poses[checker.group().camera.link].translation().x();
      }
    });
    result[c.group] = {{"scene", c.scene},
                       {"links", s.scene.robot->tree().linkCount()},
                       {"fk_calls_per_second", rate * static_cast<double>(configs.size())},
                       {"checksum", sink}};
  }
  return result;
}

json benchCollision(const BenchOptions& options) {
  json result = json::object();
  const double seconds = options.quick ? 0.05 : 1.0;
  for (const auto& c : kGroupCases) {
    const scenes::LoadedScene s = scenes::LoadedScene::load(scenes::dataDirectory() / c.scene);
    const auto checker = s.checker(c.group);
    const auto configs = randomConfigurations(checker.group(), 4096, 11);

    auto countValid = [&](std::size_t begin, std::size_t end) {
      auto ws = checker.makeWorkspace();
      std::size_t valid = 0;
      for (std::size_t i = begin; i < end; ++i) valid += checker.isValid(configs[i], ws);
      return valid;
    };
    std::size_t valid = 0;
    const double serial = passesPerSecond(seconds, [&] { valid = countValid(0, configs.size()); });

    double parallel = 0.0;
    runWithThreads(options.threads, [&] {
      parallel = passesPerSecond(seconds, [&] {
        tbb::parallel_reduce(
            tbb::blocked_range<std::size_t>(0, configs.size(), 256), std::size_t{0},
            [&](const tbb::blocked_range<std::size_t>& r, std::size_t acc) {
              return acc + countValid(r.begin(), r.end());
            },
            std::plus<>());
      });
    });
    const double n = static_cast<double>(configs.size());
    result[c.group] = {{"scene", c.scene},
                       {"robot_spheres", s.scene.robot->spheres().size()},
                       {"moving_spheres", checker.movingSphereCount()},
                       {"self_pairs_tested", checker.selfPairCount()},
                       {"triangles", s.world.triangle_count},
                       {"valid_fraction", static_cast<double>(valid) / n},
                       {"checks_per_second_1_thread", serial * n},
                       {"checks_per_second_parallel", parallel * n},
                       {"threads", options.threads},
                       {"parallel_speedup", parallel / serial}};
  }
  return result;
}

struct Benchmark {
  const char* name;
  json (*run)(const BenchOptions&);
};
json benchVisibilityEntry(const BenchOptions& options) { return benchVisibility(options.quick); }
json benchRoadmapEntry(const BenchOptions& options) {
  return benchRoadmap(options.quick, options.threads);
}
json benchLabelEntry(const BenchOptions& options) {
  return benchLabel(options.quick, options.threads);
}
json benchSweepEntry(const BenchOptions& options) {
  return benchSweep(options.quick, options.threads);
}
json benchCrowdsEntry(const BenchOptions& options) {
  return benchCrowds(options.quick, options.threads);
}
json benchCheckerEntry(const BenchOptions& options) { return benchChecker(options.quick); }
json benchScaleEntry(const BenchOptions& options) {
  return benchScale(options.quick, options.large, options.threads);
}
json benchFrontEntry(const BenchOptions& options) {
  return benchFront(options.quick, options.threads);
}

constexpr Benchmark kBenchmarks[] = {{"fk", benchFk},
                                     {"collision", benchCollision},
                                     {"checker", benchCheckerEntry},
                                     {"visibility", benchVisibilityEntry},
                                     {"roadmap", benchRoadmapEntry},
                                     {"label", benchLabelEntry},
                                     {"sweep", benchSweepEntry},
                                     {"search", benchSearch},
                                     {"crowds", benchCrowdsEntry},
                                     {"front", benchFrontEntry},
                                     {"scale", benchScaleEntry}};

}  // namespace

std::vector<std::string> benchmarkNames() {
  std::vector<std::string> names;
  for (const auto& b : kBenchmarks) names.emplace_back(b.name);
  return names;
}

void runBenchmarks(const std::string& name, const BenchOptions& options, std::ostream& out) {
  json report = {{"quick", options.quick}};
  bool found = false;
  for (const auto& b : kBenchmarks) {
    if (!name.empty() && name != b.name) continue;
    found = true;
    report[b.name] = b.run(options);
  }
  if (!found) throw std::invalid_argument("unknown benchmark '" + name + "'");
  out << report.dump(2) << '\n';
}

}  // namespace privmap::batch
