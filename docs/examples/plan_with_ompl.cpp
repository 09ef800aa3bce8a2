// plan_with_ompl: an OMPL planner on privmap's collision checking.
//
//   plan_with_ompl <scene.yaml> [group] [seconds]
//
// privmap's ConfigurationChecker answers "is this configuration of the group valid?" (bounds,
// obstacles, self-collision on sphere models); privmap/roadmap/ompl_adapters.hpp wraps it as
// an OMPL StateValidityChecker and MotionValidator on a RealVectorStateSpace with the group's
// bounds. Any OMPL geometric planner can then plan for the group: here RRTConnect, between two
// random valid configurations. The path found is checked again with the checker itself.
//
// Prints whether a path was found, its length (the roadmap metric: Euclidean in joint space)
// and whether every state and every motion along it is valid. Exit status 0 only when solved
// and valid; errors come out as one line on stderr.

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/RandomNumbers.h>

#include <cstdint>
#include <exception>
#include <iostream>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "privmap/roadmap/motion_validation.hpp"
#include "privmap/roadmap/ompl_adapters.hpp"
#include "privmap/roadmap/roadmap_queries.hpp"
#include "privmap/roadmap/sampling.hpp"
#include "privmap/roadmap/state_space.hpp"
#include "privmap/scenes/loaded_scene.hpp"

namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace privmap;

int run(int argc, char** argv) {
  const scenes::LoadedScene scene = scenes::LoadedScene::load(argv[1]);
  if (scene.scene.groups.empty()) throw std::runtime_error(std::string(argv[1]) + ": no groups");
  const std::string group = argc > 2 ? argv[2] : scene.scene.groups.front();
  const double seconds = argc > 3 ? std::stod(argv[3]) : 10.0;

  // The checker must outlive everything OMPL holds (the adapters keep a reference to it).
  const roadmap::ConfigurationChecker checker = scene.checker(group);
  // The group's box (the scene may narrow the robot's joint limits), and OMPL's view of it.
  const roadmap::GroupStateSpace space =
      roadmap::GroupStateSpace::fromGroup(checker.robot(), checker.group());
  const double resolution = roadmap::kDefaultMotionResolution;  // motion-check spacing
  roadmap::quietOmplLogs();
  ompl::RNG::setSeed(1);  // before OMPL's first random number: a repeatable run
  const ob::SpaceInformationPtr si = roadmap::makeOmplSpaceInformation(space, checker, resolution);

  // Start and goal: the first two valid samples of a seeded stream (privmap's sampler).
  const roadmap::IndexedSampler sampler(space, /*seed=*/7);
  const std::vector<std::vector<double>> ends =
      roadmap::sampleValidStates(checker, sampler, 2, 100000);
  if (ends.size() < 2) throw std::runtime_error(group + ": no valid start and goal found");
  ob::ScopedState<> start(si), goal(si);
  for (std::size_t i = 0; i < space.dimension(); ++i) {
    start[i] = ends[0][i];
    goal[i] = ends[1][i];
  }

  auto problem = std::make_shared<ob::ProblemDefinition>(si);
  problem->setStartAndGoalStates(start, goal);
  auto planner = std::make_shared<og::RRTConnect>(si);
  planner->setProblemDefinition(problem);
  planner->setup();
  const ob::PlannerStatus status = planner->solve(ob::timedPlannerTerminationCondition(seconds));
  const bool solved = status == ob::PlannerStatus::EXACT_SOLUTION;
  std::cout << "planner: " << planner->getName() << ", group " << group << " (" << space.dimension()
            << " variables)\n"
            << "solved: " << (solved ? "yes" : "no") << " (" << status.asString() << ")\n";
  if (!solved) return 1;

  // RRTConnect's path has few, far-apart states; the motions between them were checked by the
  // motion validator. Check again with the checker directly: every state, and every motion at
  // the same resolution.
  const auto& path = *problem->getSolutionPath()->as<og::PathGeometric>();
  const std::size_t d = space.dimension();
  auto ws = checker.makeWorkspace();
  roadmap::MotionWorkspace motion_ws(checker);
  bool valid = true;
  double length = 0.0;
  for (std::size_t i = 0; i < path.getStateCount(); ++i) {
    const std::span<const double> q = roadmap::omplValues(path.getState(i), d);
    valid = valid && checker.isValid(q, ws);
    if (i > 0) {
      const std::span<const double> p = roadmap::omplValues(path.getState(i - 1), d);
      valid = valid && roadmap::motionValid(checker, motion_ws, p, q, resolution);
      length += roadmap::euclideanDistance(p, q);
    }
  }
  std::cout << "path: " << path.getStateCount() << " states, length " << length
            << " (OMPL: " << path.length() << ")\n"
            << "valid: " << (valid ? "yes" : "no") << "\n";
  return valid ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 4) {
    std::cerr << "usage: plan_with_ompl <scene.yaml> [group] [seconds]\n";
    return 2;
  }
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "plan_with_ompl: " << e.what() << "\n";
    return 1;
  }
}
