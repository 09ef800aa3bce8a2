#pragma once
// The tiny test scene's arm as OMPL planners and the labeller see it: the inputs of the OMPL
// objective and baseline tests.

#include <ompl/base/ScopedState.h>

#include <cstdint>
#include <span>

#include "../test_support.hpp"
#include "privmap/labels/edge_labeller.hpp"
#include "privmap/roadmap/ompl_adapters.hpp"
#include "privmap/roadmap/roadmap_builder.hpp"
#include "privmap/roadmap/state_space.hpp"
#include "privmap/scenes/loaded_scene.hpp"
#include "privmap/scenes/occluders.hpp"
#include "privmap/scenes/scene_hash.hpp"

namespace privmap::test {

/// tests/data/tiny_scene.yaml's "arm" group with its camera's visibility kernel (rays with
/// occlusion unless told otherwise), a labeller and OMPL's space, both at resolution 0.05.
struct TinyArm {
  static constexpr double kResolution = 0.05;

  explicit TinyArm(kernels::VisibilitySettings visibility = {})
      : kernel(scenes::visibilityKernel(scene.scene, scene.device, visibility)) {}

  scenes::LoadedScene scene = scenes::LoadedScene::load(testData() / "tiny_scene.yaml");
  roadmap::ConfigurationChecker checker = scene.checker("arm");
  roadmap::GroupStateSpace space =
      roadmap::GroupStateSpace::fromGroup(checker.robot(), checker.group());
  kernels::VisibilityKernel kernel;
  batch::EdgeLabeller labeller{checker, kernel, kResolution};
  ompl::base::SpaceInformationPtr si =
      roadmap::makeOmplSpaceInformation(space, checker, kResolution);

  /// An OMPL state at q.
  ompl::base::ScopedState<> state(std::span<const double> q) const {
    ompl::base::ScopedState<> s(si);
    for (std::size_t i = 0; i < q.size(); ++i) s[i] = q[i];
    return s;
  }

  /// A PRM* roadmap of the arm (built on 2 threads).
  roadmap::RoadmapGraph roadmap(std::size_t vertices, std::uint64_t seed) const {
    roadmap::RoadmapSettings settings;
    settings.vertices = vertices;
    settings.seed = seed;
    settings.threads = 2;
    return roadmap::buildRoadmap(checker, settings, scenes::validityHash(scene.scene, "arm")).graph;
  }
};

}  // namespace privmap::test
