#pragma once
// `privmap export`: a roadmap (and its labels) as GraphML or JSON for other graph tools. The
// whole output is built in memory and written atomically, so bad input (InputError) leaves no
// file behind.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "privmap/labels/label_file.hpp"
#include "privmap/roadmap/roadmap_file.hpp"

namespace privmap::batch {

struct ExportOptions {
  std::filesystem::path roadmap;
  std::string format;  ///< "graphml" or "json"
  std::filesystem::path output;
  std::filesystem::path labels;  ///< optional: the roadmap's label file
  // gltf and glb (view_command.hpp): the scene, its robot and the paths a sweep saved.
  // (Defaults in place: callers that name only the fields above stay warning-free.)
  std::filesystem::path scene{}, paths{};
  std::string group{};
  std::vector<std::string> path_ids{};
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
/// bad roadmap, labels of another roadmap or an unknown format. gltf and glb write the scene
/// instead (exportGltf), with the roadmap's paths as animations.
void exportCommand(const ExportOptions& options);

}  // namespace privmap::batch
