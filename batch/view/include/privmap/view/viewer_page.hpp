#pragma once
// The viewer: a static web page (no server; open index.html in a browser) drawing a scene and
// its paths with three.js — orbit controls, a time slider and play button that move the robot
// and its cone along the paths, each path's trace coloured by violation, people highlighted
// while the camera sees them, a legend per path (violation fraction, length, weight), paths
// toggled or side by side, and the roadmap's edges coloured by violation as an optional layer.
// The headless renderer screenshots the same page for still pictures (URL parameters in
// docs/viewer.md).
//
// The page is four files of ours (index.html, privmap_viewer.js, privmap_viewer.css, and
// view_data.js holding the scene and paths) beside three.js r111 and its OrbitControls, copied
// from Debian's libjs-three.

#include <Eigen/Core>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "privmap/foundation/content_hash.hpp"
#include "privmap/labels/label_file.hpp"
#include "privmap/roadmap/configuration_checker.hpp"
#include "privmap/roadmap/roadmap_file.hpp"
#include "privmap/view/path_track.hpp"
#include "privmap/view/view_scene.hpp"

namespace privmap::view {

/// The roadmap drawn as the camera's path over it: a straight line per edge between the camera
/// positions at its two vertices, coloured by the edge's violation fraction V / L.
struct EdgeLayer {
  std::vector<Eigen::Vector3f> from, to;
  std::vector<float> violation_fraction;
};

/// `checker`: the roadmap's group in its scene.
EdgeLayer roadmapEdgeLayer(const roadmap::Roadmap& roadmap, const batch::LabelFile& labels,
                           const roadmap::ConfigurationChecker& checker);

struct PageContent {
  std::string title;
  const ViewScene* scene = nullptr;
  std::span<const PathTrack> paths;
  const EdgeLayer* edges = nullptr;  ///< null: no roadmap layer
};

struct PageFile {
  std::string name;  ///< relative to the page's folder
  std::string bytes;
};

/// Every file of the page. Throws InputError when three.js or the page's assets are missing
/// (naming the folder looked in: PRIVMAP_THREE_DIR overrides /usr/share/javascript/three,
/// PRIVMAP_VIEW_ASSETS_DIR the assets' folder).
std::vector<PageFile> viewerPage(const PageContent& content);

/// The hash of the page's fixed files (ours and three.js): what a cached picture of a page
/// depends on besides its data. InputError as viewerPage when one is missing.
ContentHash viewerAssetsHash();

/// The scene and paths as the page reads them (view_data.js without its assignment).
std::string viewDataJson(const PageContent& content);

}  // namespace privmap::view
