// The viewer page rendered headlessly by Chromium (the renderer of privmap run's pictures):
// the page loads without a JavaScript error, the picture is not blank, the cone is pink where
// the page says it is, and a person is drawn in their colour exactly while the camera sees
// them. Skips only when Chromium is not installed.

#include <png.h>

#include "privmap/cli/view_inputs.hpp"
#include "privmap/foundation/text_format.hpp"
#include "privmap/view/headless_renderer.hpp"
#include "privmap/view/viewer_page.hpp"
#include "view_fixture.hpp"

namespace privmap::test {
namespace {

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgba;
  std::array<int, 3> at(int x, int y) const {
    const std::size_t i = 4 * (static_cast<std::size_t>(y) * width + x);
    return {rgba[i], rgba[i + 1], rgba[i + 2]};
  }
  /// The median colour of the 5 × 5 pixels around (x, y): robust to an edge through it.
  std::array<int, 3> around(int x, int y) const {
    std::array<std::vector<int>, 3> channels;
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx) {
        const auto c = at(std::clamp(x + dx, 0, width - 1), std::clamp(y + dy, 0, height - 1));
        for (int k = 0; k < 3; ++k) channels[k].push_back(c[k]);
      }
    std::array<int, 3> out{};
    for (int k = 0; k < 3; ++k) {
      std::nth_element(channels[k].begin(), channels[k].begin() + 12, channels[k].end());
      out[k] = channels[k][12];
    }
    return out;
  }
};

Image decodePng(const std::string& bytes) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  Image out;
  if (!png_image_begin_read_from_memory(&image, bytes.data(), bytes.size())) return out;
  image.format = PNG_FORMAT_RGBA;
  out.width = static_cast<int>(image.width);
  out.height = static_cast<int>(image.height);
  out.rgba.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, out.rgba.data(), 0, nullptr)) out = {};
  return out;
}

std::string describe(const std::array<int, 3>& c) {
  return "rgb(" + std::to_string(c[0]) + ", " + std::to_string(c[1]) + ", " + std::to_string(c[2]) +
         ")";
}

const view::ScreenProbe* probe(const view::StillResult& r, const std::string& kind) {
  for (const view::ScreenProbe& p : r.probes)
    if (p.kind == kind) return &p;
  return nullptr;
}

TEST(ViewRender, HeadlessPictureShowsTheConeAndHighlightsTheSeenPerson) {
  const std::optional<std::filesystem::path> chromium = view::findChromium();
  if (!chromium) GTEST_SKIP() << "Chromium is not installed (/usr/bin/chromium)";
  const SweptTiny t;
  batch::ViewInputs in;
  in.scene = t.scene;
  in.roadmap = t.roadmap;
  in.labels = t.labels;
  in.paths = t.sweep;
  for (const auto& p : t.paths())
    in.path_ids.push_back(std::to_string(p["query"].get<std::size_t>()) + ":" +
                          numberText(p["weight"].get<double>()));
  const batch::LoadedView v = batch::loadView(in);
  // alice is region 0 (the desk is free-standing): a path with a segment that sees only her
  // and one that sees nobody, and the times (fractions of the path) of their midpoints.
  std::size_t path = v.tracks.size();
  double seen_at = 0.0, unseen_at = 0.0;
  for (std::size_t i = 0; i < v.tracks.size() && path == v.tracks.size(); ++i) {
    const view::PathTrack& track = v.tracks[i];
    std::optional<double> seen, unseen;
    for (std::size_t s = 0; s < track.seen.size(); ++s) {
      const double mid = 0.5 * (track.times[s] + track.times[s + 1]) / track.duration();
      if (track.seen[s] == std::vector<std::uint32_t>{0} && !seen) seen = mid;
      if (track.seen[s].empty() && !unseen) unseen = mid;
    }
    if (seen && unseen) path = i, seen_at = *seen, unseen_at = *unseen;
  }
  ASSERT_LT(path, v.tracks.size()) << "no path of the tiny sweep both sees alice and does not";

  view::PageContent content;
  content.title = "tiny";
  content.scene = &v.view;
  content.paths = v.tracks;
  const std::vector<view::PageFile> page = view::viewerPage(content);
  const std::string shown = "still=1&trace=0&paths=" + std::to_string(path) + "&t=";
  const std::vector<view::StillRequest> requests{{shown + numberText(seen_at), 640, 420},
                                                 {shown + numberText(unseen_at), 640, 420}};
  const std::vector<view::StillResult> stills = view::renderStills(*chromium, page, requests);
  ASSERT_EQ(stills.size(), 2u);
  for (const view::StillResult& r : stills) {
    ASSERT_TRUE(r.ok) << r.error;
    for (const std::string& line : r.console) {
      EXPECT_EQ(line.find("error"), std::string::npos) << line;
      EXPECT_EQ(line.find("Uncaught"), std::string::npos) << line;
    }
  }
  const Image seen = decodePng(stills[0].png), unseen = decodePng(stills[1].png);
  ASSERT_EQ(seen.width, 640);
  ASSERT_EQ(seen.height, 420);
  ASSERT_EQ(unseen.width, 640);

  // Not blank: a good part of the picture is not the white background.
  std::size_t drawn = 0;
  for (int y = 0; y < seen.height; ++y)
    for (int x = 0; x < seen.width; ++x) {
      const auto c = seen.at(x, y);
      drawn += c[0] < 235 || c[1] < 235 || c[2] < 235;
    }
  EXPECT_GT(drawn, static_cast<std::size_t>(0.05 * seen.width * seen.height));

  // The cone's centre is pink (red over green, blue between), whatever is behind it.
  const view::ScreenProbe* cone = probe(stills[0], "cone");
  ASSERT_NE(cone, nullptr);
  const auto pink = seen.around(cone->x, cone->y);
  EXPECT_GT(pink[0], pink[1] + 50) << describe(pink) << " at the cone";
  EXPECT_GT(pink[2], pink[1] + 15) << describe(pink) << " at the cone";

  // alice while seen: her colour (blue over red, even under the cone); unseen: grey.
  const view::ScreenProbe* alice = probe(stills[0], "person");
  ASSERT_NE(alice, nullptr);
  EXPECT_EQ(alice->name, "alice");
  const auto blue = seen.around(alice->x, alice->y);
  EXPECT_GT(blue[2], blue[0] + 25) << describe(blue) << " at alice while seen";
  const view::ScreenProbe* alice_later = probe(stills[1], "person");
  ASSERT_NE(alice_later, nullptr);
  const auto grey = unseen.around(alice_later->x, alice_later->y);
  EXPECT_LE(grey[2], grey[0]) << describe(grey) << " at alice while nobody is seen";
}

TEST(ViewRender, AFailingPageIsReportedNotSaved) {
  const std::optional<std::filesystem::path> chromium = view::findChromium();
  if (!chromium) GTEST_SKIP() << "Chromium is not installed (/usr/bin/chromium)";
  const std::vector<view::PageFile> page{
      {"index.html",
       "<!DOCTYPE html><html><body><script>undefinedFunction();</script>"
       "</body></html>"}};
  const std::vector<view::StillRequest> requests{{"", 200, 100}};
  const std::vector<view::StillResult> stills = view::renderStills(*chromium, page, requests);
  ASSERT_EQ(stills.size(), 1u);
  EXPECT_FALSE(stills[0].ok);
  EXPECT_TRUE(stills[0].png.empty());
  EXPECT_NE(stills[0].error.find("undefinedFunction"), std::string::npos) << stills[0].error;
}

}  // namespace
}  // namespace privmap::test
