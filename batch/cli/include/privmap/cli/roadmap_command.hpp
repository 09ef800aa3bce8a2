#pragma once
// `privmap roadmap`: builds a PRM* roadmap of a scene's group and writes the roadmap file.
//
// It builds its whole output in memory and write it atomically, so bad input (InputError)
// or a failed build leaves no file behind.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>

#include "privmap/roadmap/roadmap_builder.hpp"
#include "privmap/roadmap/roadmap_file.hpp"

namespace privmap::batch {

struct RoadmapCommandOptions {
  std::filesystem::path scene;
  std::string group;
  std::filesystem::path output;
  std::optional<std::size_t> vertices;  ///< unset: roadmap::defaultVertexCount(group)
  std::uint64_t seed = 1;
  std::string builder = "parallel";  ///< "parallel" or "ompl"
  std::size_t threads = 0;           ///< 0: all cores
  bool quiet = false;                ///< no progress bar
  bool allow_large = false;          ///< lift the default vertex limit
};

struct RoadmapSummary {
  std::string group;
  std::string builder;
  std::size_t threads = 0;
  std::size_t vertices = 0, edges = 0, components = 0, largest_component = 0;
  double mean_degree = 0.0;
  double seconds = 0.0;
  std::size_t file_bytes = 0;
  std::filesystem::path output;

  /// "roadmap arm_torso: 6000 vertices, 81234 edges, 1 component (largest 6000 = 100.0%),
  ///  mean degree 27.08, 41.2 s (parallel, 2 threads) -> out.roadmap"
  std::string line() const;
};

RoadmapSummary summarize(const roadmap::RoadmapGraph& graph);

/// Loads the scene, builds the roadmap (progress bar on stderr unless quiet), writes it
/// atomically to options.output and prints the summary line to `out`.
RoadmapSummary buildRoadmapCommand(const RoadmapCommandOptions& options, std::ostream& out);

}  // namespace privmap::batch
