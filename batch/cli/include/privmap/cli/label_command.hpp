#pragma once
// `privmap label`: the one expensive pass. Labels every edge of a roadmap with what the
// scene's camera sees along it (computeLabels) and writes the label file atomically.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "privmap/labels/label_stage.hpp"

namespace privmap::batch {

struct LabelCommandOptions {
  std::filesystem::path scene, roadmap, output;
  kernels::VisibilitySettings visibility;
  std::optional<double> resolution;  ///< unset: the roadmap's motion-validation resolution
  std::vector<std::string> cameras;  ///< by name; empty: the group's own camera
  std::size_t threads = 0;           ///< 0: all cores
  bool quiet = false;                ///< no progress bar
  bool allow_large = false;          ///< lift the default ray and segment limits
};

struct LabelSummary {
  LabelStats stats;
  kernels::VisibilitySettings visibility;
  std::size_t file_bytes = 0;
  std::filesystem::path output;
  /// "labels: " + describeLabelling(...) + " -> out.labels"
  std::string line() const;
};

LabelSummary labelCommand(const LabelCommandOptions& options, std::ostream& out);

}  // namespace privmap::batch
