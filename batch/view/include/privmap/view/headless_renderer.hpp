#pragma once
// Still pictures of the viewer page, from headless Chromium (WebGL through SwiftShader): one
// renderer for the interactive page and the pictures in reports. Each picture is one Chromium
// process with a fresh profile folder and every network feature off (a closed network would
// make it wait); its console is read from stderr, so a page that failed (a JavaScript error, or
// no "privmap-view: ok") is reported, never saved as a picture.

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "privmap/view/viewer_page.hpp"

namespace privmap::view {

/// Chromium's executable: $PRIVMAP_CHROMIUM, else /usr/bin/chromium; nullopt when it is not
/// there (pictures are then skipped with a note).
std::optional<std::filesystem::path> findChromium();

/// One picture of the page: its URL parameters (docs/viewer.md) and size in pixels.
struct StillRequest {
  std::string query;  ///< without '?': "still=1&t=0.5"
  int width = 1200, height = 800;
  double timeout_seconds = 90.0;
};

/// A point the page reported on screen in its last frame: a person's torso or a cone's centre,
/// in pixels.
struct ScreenProbe {
  std::string kind;  ///< "person" or "cone"
  int x = 0, y = 0;
  std::string name;  ///< the person's or the path's
};

struct StillResult {
  bool ok = false;
  std::string error;                 ///< one line: why there is no picture
  std::vector<std::string> console;  ///< the page's console lines
  std::vector<ScreenProbe> probes;
  std::string png;  ///< the picture's bytes (when ok)
  double seconds = 0.0;
};

/// Writes the page's files into a fresh temporary folder (removed afterwards) and renders each
/// request of it, one Chromium process each, all at once. Never throws for a page or browser
/// failure: each result says what failed.
std::vector<StillResult> renderStills(const std::filesystem::path& chromium,
                                      std::span<const PageFile> page,
                                      std::span<const StillRequest> requests);

}  // namespace privmap::view
