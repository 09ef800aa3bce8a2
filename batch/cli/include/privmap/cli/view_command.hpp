#pragma once
// `privmap view`: the viewer page (privmap/view/viewer_page.hpp) of a scene and the paths a
// sweep saved, written as a folder that appears whole or not at all; open DIR/index.html.
// Also the glTF half of `privmap export` (--format gltf|glb), which shows the same inputs.

#include <filesystem>
#include <ostream>
#include <string>

#include "privmap/cli/view_inputs.hpp"
#include "privmap/view/gltf_writer.hpp"

namespace privmap::batch {

struct ViewOptions : ViewInputs {
  std::filesystem::path output;  ///< the page's folder
  std::string title;             ///< empty: the scene's name and group
  bool edges = false;            ///< the roadmap's edges as a layer (needs --labels)
};

/// Writes the page; prints one line saying what it holds. InputError for bad input (and no
/// folder written).
void viewCommand(const ViewOptions& options, std::ostream& out);

/// Writes the scene, robot and paths as one glTF file (atomically).
void exportGltf(const ViewInputs& inputs, const std::filesystem::path& output,
                view::GltfContainer container);

}  // namespace privmap::batch
