#pragma once
// `privmap label`: the one expensive pass. Labels every edge of a roadmap with what the
// scene's camera sees along it and writes the label file atomically.

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>

#include "privmap/batch/edge_labeller.hpp"
#include "privmap/batch/label_file.hpp"
#include "privmap/kernels/visibility.hpp"

namespace privmap::batch {

struct LabelCommandOptions {
  std::filesystem::path scene, roadmap, output;
  kernels::VisibilitySettings visibility;
  std::optional<double> resolution;  ///< unset: the roadmap's motion-validation resolution
  std::size_t threads = 0;           ///< 0: all cores
  bool quiet = false;                ///< no progress bar
};

struct LabelSummary {
  LabelStats stats;
  std::string model;  ///< "rays (1024, occlusion on)" or "analytic"
  std::size_t file_bytes = 0;
  std::filesystem::path output;

  /// "labels: 52011 edges, 401234 segments, 12.3 M rays traced, 8.1% of segments needed
  ///  rays, 3.2% of roadmap length violating, 14.2 s (rays 1024, occlusion on, 2 threads),
  ///  24.1 bytes/edge -> out.labels"
  std::string line() const;
};

/// Turns command-line model/occlusion words into settings (InputError for unknown words).
kernels::VisibilitySettings visibilitySettings(const std::string& model,
                                               const std::string& occlusion, std::size_t rays);
/// "rays (1024, occlusion on)" / "analytic".
std::string describeVisibility(const kernels::VisibilitySettings& settings);

LabelSummary labelCommand(const LabelCommandOptions& options, std::ostream& out);

}  // namespace privmap::batch
