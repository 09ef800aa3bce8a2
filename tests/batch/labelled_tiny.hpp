#pragma once
// The tiny test scene's arm roadmap and its labels, made through the `privmap roadmap` and
// `privmap label` functions in a temporary folder: the inputs of label, export and sweep tests.

#include <fstream>
#include <sstream>
#include <string>

#include "../test_support.hpp"
#include "privmap/cli/label_command.hpp"
#include "privmap/cli/roadmap_command.hpp"

namespace privmap::test {

/// Labels of the tiny scene's arm roadmap, written through `privmap label` (as a function).
struct LabelledTiny {
  TempDir dir;
  std::filesystem::path scene, roadmap, labels;
  batch::LabelSummary summary;
  std::string line;

  explicit LabelledTiny(kernels::VisibilitySettings settings = {}, std::size_t vertices = 50) {
    scene = dir.write("tiny.yaml", readAll(testData() / "tiny_scene.yaml"));
    // The scene names its robot relative to itself.
    std::filesystem::copy(testData() / "two_link.yaml", dir / "two_link.yaml");
    std::filesystem::copy(testData() / "two_link.urdf", dir / "two_link.urdf");
    batch::RoadmapCommandOptions r;
    r.scene = scene;
    r.group = "arm";
    r.vertices = vertices;
    r.quiet = true;
    r.output = roadmap = dir / "arm.roadmap";
    std::ostringstream ignored;
    batch::buildRoadmapCommand(r, ignored);
    batch::LabelCommandOptions o;
    o.scene = scene;
    o.roadmap = roadmap;
    o.output = labels = dir / "arm.labels";
    o.visibility = settings;
    o.quiet = true;
    std::ostringstream out;
    summary = batch::labelCommand(o, out);
    line = out.str();
  }

  /// Another roadmap of the same scene and group (`vertices` of them), written to DIR/name.
  std::filesystem::path otherRoadmap(const std::string& name, std::size_t vertices = 40) const {
    batch::RoadmapCommandOptions r;
    r.scene = scene;
    r.group = "arm";
    r.vertices = vertices;
    r.quiet = true;
    r.output = dir / name;
    std::ostringstream ignored;
    batch::buildRoadmapCommand(r, ignored);
    return r.output;
  }
};

}  // namespace privmap::test
