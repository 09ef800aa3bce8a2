// plan_privately_with_ompl: an OMPL planner optimizing privmap's privacy cost.
//
//   plan_privately_with_ompl <scene.yaml> [group] [seconds per weight, default 10] [folder]
//
// batch::PrivacyObjective (privmap/labels/privacy_objective.hpp) is an OMPL optimization
// objective: each motion the planner considers is labelled on the fly with what the camera
// sees along it, and costs the paper's privacy cost of its length L and violating length V.
// Here OMPL's RRT* plans the same query twice, on the same collision checking as
// plan_with_ompl: under w = -5 (a "double agent", for whom unseen length costs 5 times its
// length and seen length a fifth) and under w = 1 (plain path length). Each path is then
// labelled again with the labeller, motion by motion, and the program prints per weight its
// length, its violation fraction (the share of its length along which the camera sees someone's
// private region) and its cost under both weights. RRT* is asymptotically optimal, not fast,
// and every motion it considers is labelled: within 2 s on manipulation_3's arm_torso both
// weights find paths seen along about half their length, and the double agent's path sees
// all the way (a longer path, cheaper for it) only after some 40 000 labelled motions (10 s on
// a 2-core machine, the default budget).
//
// Given a folder, each path is also written there as a trajectory file for `privmap audit`
// (rrtstar_w-5.csv, rrtstar_w1.csv: a header of the group's joint names, a state a row).
//
// Exit status 0 when both weights found a path; errors come out as one line on stderr.

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/RandomNumbers.h>

#include <exception>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <numeric>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "privmap/labels/edge_labeller.hpp"
#include "privmap/labels/privacy_cost.hpp"
#include "privmap/labels/privacy_objective.hpp"
#include "privmap/roadmap/motion_validation.hpp"
#include "privmap/roadmap/ompl_adapters.hpp"
#include "privmap/roadmap/roadmap_queries.hpp"
#include "privmap/roadmap/sampling.hpp"
#include "privmap/roadmap/state_space.hpp"
#include "privmap/scenes/loaded_scene.hpp"
#include "privmap/scenes/occluders.hpp"

namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace privmap;

// What the camera sees along a path, motion by motion, as the labeller measures each motion
// (segments of at most the labeller's resolution): length L and violating length V.
struct PathExposure {
  std::vector<double> lengths, violations;

  double length() const { return std::accumulate(lengths.begin(), lengths.end(), 0.0); }
  double violation() const { return std::accumulate(violations.begin(), violations.end(), 0.0); }
  /// The path's privacy cost under weight w: what PrivacyObjective charges for it.
  double cost(double w) const {
    double c = 0.0;
    for (std::size_t i = 0; i < lengths.size(); ++i)
      c += batch::privacyCost(w, lengths[i], violations[i]);
    return c;
  }
};

PathExposure labelPath(const og::PathGeometric& path, const batch::EdgeLabeller& labeller,
                       std::size_t d) {
  PathExposure out;
  auto ws = labeller.makeWorkspace();
  std::vector<batch::RegionSeen> seen;
  for (std::size_t i = 1; i < path.getStateCount(); ++i) {
    const std::span<const double> a = roadmap::omplValues(path.getState(i - 1), d);
    const std::span<const double> b = roadmap::omplValues(path.getState(i), d);
    const double length = roadmap::euclideanDistance(a, b);
    const batch::MotionTally t = labeller.label(a, b, length, ws, seen);
    seen.clear();
    out.lengths.push_back(length);
    out.violations.push_back(
        batch::measures(length, t.segments, t.violating, t.exposed_rays, labeller.bundleRays())
            .violation);
  }
  return out;
}

/// The path as a trajectory file: the group's joint names, then one state a row.
void writeTrajectory(const std::filesystem::path& file, const og::PathGeometric& path,
                     const roadmap::ConfigurationChecker& checker) {
  std::ofstream out(file);
  const auto& group = checker.group();
  for (std::size_t k = 0; k < group.dimension(); ++k)
    out << (k ? "," : "") << checker.robot().variables()[group.variables[k]].name;
  out << '\n' << std::setprecision(17);
  for (std::size_t i = 0; i < path.getStateCount(); ++i) {
    const std::span<const double> q = roadmap::omplValues(path.getState(i), group.dimension());
    for (std::size_t k = 0; k < q.size(); ++k) out << (k ? "," : "") << q[k];
    out << '\n';
  }
  if (!out.flush()) throw std::runtime_error(file.string() + ": cannot write the trajectory");
}

int run(int argc, char** argv) {
  const scenes::LoadedScene scene = scenes::LoadedScene::load(argv[1]);
  if (scene.scene.groups.empty()) throw std::runtime_error(std::string(argv[1]) + ": no groups");
  const std::string group = argc > 2 ? argv[2] : scene.scene.groups.front();
  const double seconds = argc > 3 ? std::stod(argv[3]) : 10.0;
  const std::filesystem::path folder = argc > 4 ? argv[4] : "";
  if (!folder.empty()) std::filesystem::create_directories(folder);

  // The checker, the camera's visibility kernel (the default model: a ray bundle, people and
  // obstacles occlude) and the labeller must outlive everything OMPL holds.
  const roadmap::ConfigurationChecker checker = scene.checker(group);
  const kernels::VisibilityKernel kernel =
      scenes::visibilityKernel(scene.scene, scene.device, kernels::VisibilitySettings{});
  const double resolution = roadmap::kDefaultMotionResolution;  // motion checks and labels
  const batch::EdgeLabeller labeller(checker, kernel, resolution);
  const roadmap::GroupStateSpace space =
      roadmap::GroupStateSpace::fromGroup(checker.robot(), checker.group());
  roadmap::quietOmplLogs();
  ompl::RNG::setSeed(1);  // before OMPL's first random number
  const ob::SpaceInformationPtr si = roadmap::makeOmplSpaceInformation(space, checker, resolution);

  // Start and goal: the first two valid samples of a seeded stream, as in plan_with_ompl.
  const roadmap::IndexedSampler sampler(space, /*seed=*/7);
  const std::vector<std::vector<double>> ends =
      roadmap::sampleValidStates(checker, sampler, 2, 100000);
  if (ends.size() < 2) throw std::runtime_error(group + ": no valid start and goal found");
  ob::ScopedState<> start(si), goal(si);
  for (std::size_t i = 0; i < space.dimension(); ++i) {
    start[i] = ends[0][i];
    goal[i] = ends[1][i];
  }
  std::cout << "group " << group << " (" << space.dimension() << " variables), RRT* for " << seconds
            << " s per weight\n"
            << std::fixed << std::setprecision(4);

  constexpr double kWeights[] = {-5.0, 1.0};
  bool all_solved = true;
  for (const double w : kWeights) {
    auto objective = std::make_shared<batch::PrivacyObjective>(si, labeller, w);
    auto problem = std::make_shared<ob::ProblemDefinition>(si);
    problem->setStartAndGoalStates(start, goal);
    problem->setOptimizationObjective(objective);
    auto planner = std::make_shared<og::RRTstar>(si);
    planner->setProblemDefinition(problem);
    planner->setup();
    // The objective's cost threshold is 0, so RRT* improves its path until the time is up.
    const ob::PlannerStatus status = planner->solve(ob::timedPlannerTerminationCondition(seconds));
    std::cout << "weight " << std::setprecision(0) << w << std::setprecision(4) << ": ";
    if (status != ob::PlannerStatus::EXACT_SOLUTION) {
      std::cout << "no path (" << status.asString() << ")\n";
      all_solved = false;
      continue;
    }
    const auto& path = *problem->getSolutionPath()->as<og::PathGeometric>();
    const PathExposure e = labelPath(path, labeller, space.dimension());
    const double length = e.length();
    std::cout << "path of " << path.getStateCount() << " states, length " << length
              << ", violation fraction " << (length > 0.0 ? e.violation() / length : 0.0)
              << ", cost at w = -5 " << e.cost(-5.0) << ", at w = 1 " << e.cost(1.0) << " ("
              << objective->motionCostCalls() << " motions labelled while planning)\n";
    if (!folder.empty()) {
      std::ostringstream name;
      name << "rrtstar_w" << std::setprecision(0) << w << ".csv";
      writeTrajectory(folder / name.str(), path, checker);
    }
  }
  return all_solved ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 5) {
    std::cerr << "usage: plan_privately_with_ompl <scene.yaml> [group] [seconds per weight] "
                 "[folder]\n";
    return 2;
  }
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "plan_privately_with_ompl: " << e.what() << "\n";
    return 1;
  }
}
