#pragma once
// `privmap roadmap` and `privmap export`.
//
// Both build their whole output in memory and write it atomically, so bad input (InputError)
// or a failed build leaves no file behind.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>

#include "privmap/batch/label_file.hpp"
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

struct ExportOptions {
  std::filesystem::path roadmap;
  std::string format;  ///< "graphml" or "json"
  std::filesystem::path output;
  std::filesystem::path labels;  ///< optional: the roadmap's label file
};

/// GraphML as OMPL's PlannerData::printGraphML lays it out (node key "coords": the state as
/// comma-separated numbers; edge key "weight": the length), but undirected with one <edge>
/// per roadmap edge; networkx.read_graphml reads it as a Graph. With labels, each edge also
/// carries "violation" (V), "exposure", "segments", "blocked" (labels of a crowd instance) and
/// one "seen:<region>" length per region (default 0, written only where it is not).
void writeGraphml(const roadmap::Roadmap& roadmap, const LabelFile* labels, std::ostream& out);

/// {"format": "privmap-roadmap", "version", "group", "joints", "lower", "upper", "scene_hash",
///  "builder", "seed", "resolution", "vertices": [[q...], ...], "edges": [[a, b, length], ...]}
/// With labels, also "labels": {"model", "occlusion", "rays", "resolution", "regions",
/// "label_checksum"} and "edge_labels": [{"violation", "exposure", "segments", "blocked",
/// "seen": {region: length}}, ...] in the order of "edges".
nlohmann::json roadmapJson(const roadmap::Roadmap& roadmap, const LabelFile* labels = nullptr);

/// Reads the roadmap (and labels) and writes them in the format atomically. InputError for a
/// bad roadmap, labels of another roadmap or an unknown format.
void exportCommand(const ExportOptions& options);

}  // namespace privmap::batch
