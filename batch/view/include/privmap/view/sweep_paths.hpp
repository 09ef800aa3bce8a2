#pragma once
// The paths a sweep saved (paths.jsonl of a sweep folder written with --save-paths), chosen by
// id for the viewer and the glTF export. A path's id is "Q:W", query Q at weight W as runs.csv
// writes them ("3:-5"); "Q" alone chooses every weight of query Q.

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "privmap/roadmap/roadmap_file.hpp"
#include "privmap/view/path_track.hpp"

namespace privmap::view {

/// The chosen paths of the sweep folder, in the order asked (each id's weights in the file's
/// order); with no ids, every weight of the folder's first query. Throws InputError naming the
/// file and field for: a folder without paths.jsonl, a manifest whose roadmap checksum is not
/// `roadmap`'s (paths of another roadmap), a malformed line, an id that names no saved path.
std::vector<ViewPath> loadSweepPaths(const std::filesystem::path& folder,
                                     const roadmap::Roadmap& roadmap,
                                     const std::string& roadmap_label,
                                     std::span<const std::string> ids);

/// "query 3, w = -5", how the viewer and the glTF animations name a path.
std::string pathName(std::size_t query, double weight);

}  // namespace privmap::view
