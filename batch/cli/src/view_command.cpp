#include "privmap/cli/view_command.hpp"

#include <CLI/CLI.hpp>
#include <iostream>
#include <nlohmann/json.hpp>

#include "privmap/cli/commands.hpp"
#include "privmap/foundation/atomic_file.hpp"
#include "privmap/foundation/content_hash.hpp"
#include "privmap/foundation/input_error.hpp"
#include "privmap/foundation/output_folder.hpp"
#include "privmap/view/viewer_page.hpp"

namespace privmap::batch {

void viewCommand(const ViewOptions& options, std::ostream& out) {
  requireSafeViewOutput(options.output, options);
  if (options.edges && options.labels.empty())
    throw InputError("--edges: needs --labels (edges are coloured by their violation)");
  const LoadedView v = loadView(options);
  std::optional<view::EdgeLayer> edges;
  if (options.edges)
    edges = view::roadmapEdgeLayer(*v.roadmap, *v.labels, v.scene.checker(v.view.group));
  view::PageContent content;
  content.title = options.title.empty() ? v.view.name + " (" + v.view.group + ")" : options.title;
  content.scene = &v.view;
  content.paths = v.tracks;
  content.edges = edges ? &*edges : nullptr;
  const std::vector<view::PageFile> files = view::viewerPage(content);
  // The folder is its contents: the same page written again may replace it, nothing else.
  Hasher h;
  h.string("privmap view v1");
  for (const view::PageFile& f : files) h.string(f.name).string(f.bytes);
  const ContentHash inputs = h.digest();
  OutputFolder folder(options.output, inputs);
  for (const view::PageFile& f : files) folder.write(f.name, f.bytes);
  folder.write("manifest.json", nlohmann::json{{"format", "privmap-view"},
                                               {"inputs_hash", inputs.hex()},
                                               {"scene", options.scene.string()},
                                               {"group", v.view.group},
                                               {"paths", v.tracks.size()}}
                                        .dump(2) +
                                    "\n");
  folder.commit();
  out << "view: " << v.view.name << " (" << v.view.group << "), " << v.tracks.size() << " paths"
      << (edges ? ", roadmap edges" : "") << " -> " << (options.output / "index.html").string()
      << '\n';
}

void exportGltf(const ViewInputs& inputs, const std::filesystem::path& output,
                view::GltfContainer container) {
  requireSafeViewOutput(output, inputs);
  const LoadedView v = loadView(inputs);
  writeFileAtomically(output, view::writeGltf(v.view, v.tracks, container));
}

void addViewCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "view", "Write a static web page (three.js) showing a scene and the paths a sweep saved");
  auto options = std::make_shared<ViewOptions>();
  cmd->add_option("--scene", options->scene, "Scene file")->required();
  cmd->add_option("--group", options->group, "Planning group (default: the roadmap's)");
  cmd->add_option("--roadmap", options->roadmap, "Roadmap the paths are on");
  cmd->add_option("--labels", options->labels, "Labels of the roadmap (the tracks' camera model)");
  cmd->add_option("--paths", options->paths, "Sweep folder written with --save-paths");
  cmd->add_option("--path", options->path_ids,
                  "Path to show, Q:W (query, weight) or Q (every weight); repeatable");
  cmd->add_flag("--edges", options->edges, "Add the roadmap's edges, coloured by violation");
  cmd->add_option("--title", options->title, "Title shown in the legend");
  cmd->add_option("-o,--output", options->output, "Output folder")->required();
  cmd->callback([options] { viewCommand(*options, std::cout); });
}

}  // namespace privmap::batch
