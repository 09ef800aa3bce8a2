#pragma once
// Roadmap and label files of the tests' tiny scene (tests/data/tiny_scene.yaml), made through
// the library: the seeds of the binary fuzz targets, and the roadmap labels are checked against.

#include <string>
#include <utility>
#include <vector>

#include "privmap/roadmap/roadmap_file.hpp"

namespace privmap::fuzz {

/// {file name, bytes}: roadmaps of the arm (2-D) and mobile (3-D) groups.
std::vector<std::pair<std::string, std::string>> tinyRoadmapFiles();

/// {file name, bytes}: labels of the arm roadmap with the rays model (occlusion on), the
/// analytic model, and the rays labels with a blocked-edge mask, as a crowd instance writes.
std::vector<std::pair<std::string, std::string>> tinyLabelFiles();

/// The arm roadmap the labels were computed for (built once).
const roadmap::Roadmap& tinyArmRoadmap();

}  // namespace privmap::fuzz
