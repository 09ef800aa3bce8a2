#include "privmap/cli/export_command.hpp"

#include <CLI/CLI.hpp>
#include <iostream>
#include <sstream>

#include "privmap/cli/commands.hpp"
#include "privmap/cli/view_command.hpp"
#include "privmap/foundation/atomic_file.hpp"
#include "privmap/foundation/input_error.hpp"
#include "privmap/foundation/output_path.hpp"
#include "privmap/foundation/text_format.hpp"
#include "privmap/labels/label_settings.hpp"

namespace privmap::batch {

namespace {

void xmlEscape(std::ostream& out, const std::string& s) {
  for (const char c : s) {
    switch (c) {
      case '&':
        out << "&amp;";
        break;
      case '<':
        out << "&lt;";
        break;
      case '>':
        out << "&gt;";
        break;
      case '"':
        out << "&quot;";
        break;
      default:
        out << c;
    }
  }
}

}  // namespace

void writeGraphml(const roadmap::Roadmap& roadmap, const LabelFile* labels, std::ostream& out) {
  const auto& g = roadmap.graph;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<graphml xmlns=\"http://graphml.graphdrawing.org/xmlns\" "
         "xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
         "xsi:schemaLocation=\"http://graphml.graphdrawing.org/xmlns "
         "http://graphml.graphdrawing.org/xmlns/1.0/graphml.xsd\">\n"
         "  <key id=\"key0\" for=\"node\" attr.name=\"coords\" attr.type=\"string\" />\n"
         "  <key id=\"key1\" for=\"edge\" attr.name=\"weight\" attr.type=\"double\" />\n"
         "  <key id=\"key2\" for=\"graph\" attr.name=\"group\" attr.type=\"string\" />\n"
         "  <key id=\"key3\" for=\"graph\" attr.name=\"joints\" attr.type=\"string\" />\n"
         "  <key id=\"key4\" for=\"graph\" attr.name=\"scene_hash\" attr.type=\"string\" />\n";
  if (labels) {
    out << "  <key id=\"key5\" for=\"edge\" attr.name=\"violation\" attr.type=\"double\" />\n"
           "  <key id=\"key6\" for=\"edge\" attr.name=\"exposure\" attr.type=\"double\" />\n"
           "  <key id=\"key7\" for=\"edge\" attr.name=\"segments\" attr.type=\"int\" />\n"
           "  <key id=\"key8\" for=\"edge\" attr.name=\"blocked\" attr.type=\"boolean\">"
           "<default>false</default></key>\n";
    for (std::size_t r = 0; r < labels->info.regions.size(); ++r) {
      out << "  <key id=\"seen" << r << "\" for=\"edge\" attr.name=\"seen:";
      xmlEscape(out, labels->info.regions[r]);
      out << "\" attr.type=\"double\"><default>0</default></key>\n";
    }
  }
  out << "  <graph id=\"G\" edgedefault=\"undirected\" parse.nodeids=\"canonical\" "
         "parse.edgeids=\"canonical\" parse.order=\"nodesfirst\">\n";
  out << "    <data key=\"key2\">";
  xmlEscape(out, roadmap.info.group);
  out << "</data>\n    <data key=\"key3\">";
  for (std::size_t j = 0; j < roadmap.info.joints.size(); ++j) {
    if (j) out << ',';
    xmlEscape(out, roadmap.info.joints[j]);
  }
  out << "</data>\n    <data key=\"key4\">" << roadmap.info.scene_hash.hex() << "</data>\n";
  for (std::size_t v = 0; v < g.vertexCount(); ++v) {
    out << "    <node id=\"n" << v << "\">\n      <data key=\"key0\">";
    const auto q = g.state(v);
    for (std::size_t j = 0; j < q.size(); ++j) {
      if (j) out << ',';
      putNumber(out, q[j]);
    }
    out << "</data>\n    </node>\n";
  }
  for (std::size_t e = 0; e < g.edgeCount(); ++e) {
    out << "    <edge id=\"e" << e << "\" source=\"n" << g.source(e) << "\" target=\"n"
        << g.target(e) << "\">\n      <data key=\"key1\">";
    putNumber(out, g.length(e));
    out << "</data>\n";
    if (labels) {
      const EdgeLabels& l = labels->labels;
      const MotionMeasures m = l.measuresOf(e, g.length(e), labels->info.bundleRays());
      out << "      <data key=\"key5\">";
      putNumber(out, m.violation);
      out << "</data>\n      <data key=\"key6\">";
      putNumber(out, m.exposure);
      out << "</data>\n      <data key=\"key7\">" << l.segments[e] << "</data>\n";
      if (!l.blocked.empty() && l.blocked[e]) out << "      <data key=\"key8\">true</data>\n";
      for (const RegionSeen& seen : l.regionsSeen(e)) {
        out << "      <data key=\"seen" << seen.region << "\">";
        putNumber(out, seenLength(g.length(e), l.segments[e], seen));
        out << "</data>\n";
      }
    }
    out << "    </edge>\n";
  }
  out << "  </graph>\n</graphml>\n";
}

nlohmann::json roadmapJson(const roadmap::Roadmap& roadmap, const LabelFile* labels) {
  using nlohmann::json;
  const auto& g = roadmap.graph;
  json vertices = json::array();
  for (std::size_t v = 0; v < g.vertexCount(); ++v) {
    const auto q = g.state(v);
    vertices.push_back(json(std::vector<double>(q.begin(), q.end())));
  }
  json edges = json::array();
  for (std::size_t e = 0; e < g.edgeCount(); ++e)
    edges.push_back({g.source(e), g.target(e), g.length(e)});
  json out = {{"format", "privmap-roadmap"},
              {"version", roadmap::kRoadmapFormatVersion},
              {"group", roadmap.info.group},
              {"joints", roadmap.info.joints},
              {"lower", roadmap.info.lower},
              {"upper", roadmap.info.upper},
              {"scene_hash", roadmap.info.scene_hash.hex()},
              {"roadmap_checksum", roadmap.checksum.hex()},
              {"builder", roadmap::builderName(roadmap.info.builder)},
              {"seed", roadmap.info.seed},
              {"resolution", roadmap.info.resolution},
              {"vertices", std::move(vertices)},
              {"edges", std::move(edges)}};
  if (!labels) return out;

  const LabelInfo& info = labels->info;
  const bool rays = info.visibility.model == kernels::VisibilityModel::Rays;
  out["labels"] = visibilityJson(info.visibility);
  out["labels"].update({{"resolution", info.resolution},
                        {"regions", info.regions},
                        {"label_checksum", labels->checksum.hex()}});
  json edge_labels = json::array();
  for (std::size_t e = 0; e < g.edgeCount(); ++e) {
    const EdgeLabels& l = labels->labels;
    const MotionMeasures m = l.measuresOf(e, g.length(e), info.bundleRays());
    json seen = json::object();
    for (const RegionSeen& s : l.regionsSeen(e))
      seen[info.regions[s.region]] = seenLength(g.length(e), l.segments[e], s);
    edge_labels.push_back({{"violation", m.violation},
                           {"exposure", rays ? json(m.exposure) : json(nullptr)},
                           {"segments", l.segments[e]},
                           {"blocked", !l.blocked.empty() && l.blocked[e] != 0},
                           {"seen", std::move(seen)}});
  }
  out["edge_labels"] = std::move(edge_labels);
  return out;
}

void exportCommand(const ExportOptions& options) {
  if (options.format == "gltf" || options.format == "glb") {
    if (options.scene.empty()) throw InputError("--scene: needed by --format " + options.format);
    exportGltf({options.scene, options.group, options.roadmap, options.labels, options.paths,
                options.path_ids},
               options.output,
               options.format == "glb" ? view::GltfContainer::Binary : view::GltfContainer::Text);
    return;
  }
  if (options.format != "graphml" && options.format != "json")
    throw InputError("--format: unknown format '" + options.format +
                     "' (expected graphml, json, gltf or glb)");
  if (options.roadmap.empty()) throw InputError("--roadmap: needed by --format " + options.format);
  requireSafeOutput("-o", options.output,
                    {{"--roadmap", options.roadmap}, {"--labels", options.labels}});
  const roadmap::Roadmap r = roadmap::loadRoadmap(options.roadmap);
  std::optional<LabelFile> labels;
  if (!options.labels.empty()) {
    labels = loadLabels(options.labels);
    requireLabelsForRoadmap(*labels, options.labels.string(), r, options.roadmap.string());
  }
  const LabelFile* l = labels ? &*labels : nullptr;
  std::ostringstream text;
  if (options.format == "graphml")
    writeGraphml(r, l, text);
  else
    text << roadmapJson(r, l).dump() << '\n';
  writeFileAtomically(options.output, text.str());
}
void addExportCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "export", "Write a roadmap as GraphML (networkx, OMPL layout) or JSON, a scene as glTF");
  auto options = std::make_shared<ExportOptions>();
  cmd->add_option("--roadmap", options->roadmap, "Roadmap file (graphml, json; gltf with paths)");
  cmd->add_option("--labels", options->labels,
                  "Label file of the roadmap (adds V, exposure, seen lengths)");
  cmd->add_option("--scene", options->scene, "gltf, glb: the scene to draw");
  cmd->add_option("--group", options->group, "gltf, glb: planning group (default: the roadmap's)");
  cmd->add_option("--paths", options->paths, "gltf, glb: sweep folder written with --save-paths");
  cmd->add_option("--path", options->path_ids, "gltf, glb: path Q:W or Q to animate; repeatable");
  cmd->add_option("--format", options->format, "graphml, json, gltf or glb")
      ->check(CLI::IsMember({"graphml", "json", "gltf", "glb"}))
      ->required();
  cmd->add_option("-o,--output", options->output, "Output file")->required();
  cmd->callback([options] { exportCommand(*options); });
}

}  // namespace privmap::batch
