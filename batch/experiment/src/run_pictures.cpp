#include "run_pictures.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "privmap/foundation/atomic_file.hpp"
#include "privmap/foundation/output_folder.hpp"
#include "privmap/foundation/stopwatch.hpp"
#include "privmap/foundation/text_format.hpp"
#include "privmap/labels/label_rig.hpp"
#include "privmap/scenes/occluders.hpp"
#include "privmap/view/headless_renderer.hpp"
#include "privmap/view/sweep_paths.hpp"
#include "privmap/view/viewer_page.hpp"
#include "run_state.hpp"

namespace privmap::batch::run {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The two pictures of a study: the page's URL parameters (docs/viewer.md) and sizes.
const view::StillRequest kScenePicture{"still=1&paths=1&snapshots=4&trace=0&t=0", 1200, 800};
const view::StillRequest kPathsPicture{"still=1&layout=side&snapshots=6&t=0.5", 1800, 640};

/// The weights a study's pictures show: its most negative weight, 1, its largest (−5 and 5
/// when the study has no weight on that side).
std::vector<double> pictureWeights(const Study& s) {
  const auto [lo, hi] = std::minmax_element(s.weights.begin(), s.weights.end());
  return {*lo < -1.0 ? *lo : -5.0, 1.0, *hi > 1.0 ? *hi : 5.0};
}

/// The query whose violating path (weight 0) violates most beyond its preserving path (weight
/// 2), all three solved; those with both ends out of view first, then the lowest index.
std::optional<std::size_t> representativeQuery(const SweepResult& result) {
  std::optional<std::size_t> best;
  double best_gap = 0.0;
  bool best_clear = false;
  for (std::size_t q = 0; q < result.queries; ++q) {
    if (!result.at(q, 0).solved || !result.at(q, 1).solved || !result.at(q, 2).solved) continue;
    const bool clear = result.ends_in_view[q] == 0;
    const double gap = result.at(q, 0).violationFraction() - result.at(q, 2).violationFraction();
    if (!best || (clear && !best_clear) || (clear == best_clear && gap > best_gap)) {
      best = q;
      best_gap = gap;
      best_clear = clear;
    }
  }
  return best;
}

std::vector<std::vector<double>> waypoints(const PathRecord& path,
                                           const roadmap::RoadmapGraph& graph,
                                           const SweepQuery& query) {
  std::vector<std::vector<double>> out{query.start.q};
  for (const std::uint32_t v : path.vertices) {
    const auto q = graph.state(v);
    out.emplace_back(q.begin(), q.end());
  }
  out.push_back(query.goal.q);
  return out;
}

/// The study's three paths of its representative query, as tracks; empty (with `job.note`)
/// when no query is solved at all three weights.
std::vector<view::PathTrack> pictureTracks(const RunState& st, PictureJob& job) {
  const Study& s = *job.sweep->study;
  const SceneEntry& scene = st.scenes.at(s.scene);
  const roadmap::Roadmap& roadmap = *job.sweep->labels->roadmap->roadmap;
  const LabelFile& labels = *job.sweep->labels->labels;
  const StageQueries drawn =
      drawStageQueries(scene.loaded, roadmap, labels, studySweepSettings(st, s), st.log.progress);
  const std::vector<double> weights = pictureWeights(s);
  const EdgeMeasures edges(roadmap.graph, labels.labels, labels.info.bundleRays());
  const SweepResult result = runSweep(roadmap.graph, edges, labels.info.regions.size(),
                                      drawn.queries, weights, st.options.threads);
  const std::optional<std::size_t> query = representativeQuery(result);
  if (!query) {
    job.note =
        "no query is solved at w = " + numberText(weights[0]) + ", 1 and " + numberText(weights[2]);
    return {};
  }
  job.query = *query;
  const roadmap::ConfigurationChecker checker = scene.loaded.checker(s.group);
  // Tracks seen through the labels' own cameras (the viewer draws the group's camera's cone).
  const LabelRig rig(scene.loaded, checker, labels.info.visibility, labels.info.cameras,
                     labels.info.resolution, "labels: camera names");
  const EdgeLabeller& labeller = rig.labeller();
  std::vector<view::PathTrack> tracks;
  const char* roles[] = {"violating", "agnostic", "preserving"};
  for (std::size_t w = 0; w < weights.size(); ++w) {
    const PathRecord& record = result.at(*query, w);
    const view::ViewPath path{view::pathName(*query, weights[w]) + " (" + roles[w] + ")", *query,
                              weights[w], waypoints(record, roadmap.graph, drawn.queries[*query])};
    tracks.push_back(view::trackPath(labeller, path));
    // The report quotes the sweep's own measures of the path (from the labels).
    job.paths.push_back({roles[w], weights[w], record.violationFraction(), record.length});
  }
  return tracks;
}

/// Computes, renders and commits one study's picture folder; sets job.note on a failure.
void drawPictures(const RunState& st, PictureJob& job, const fs::path& chromium) {
  const Study& s = *job.sweep->study;
  const std::vector<view::PathTrack> tracks = pictureTracks(st, job);
  if (tracks.empty()) return;
  const view::ViewScene scene = view::viewScene(st.scenes.at(s.scene).loaded, s.group);
  view::PageContent content;
  content.title = titleOf(s);
  content.scene = &scene;
  content.paths = tracks;
  const std::vector<view::PageFile> page = view::viewerPage(content);
  const std::vector<view::StillRequest> requests{kScenePicture, kPathsPicture};
  const std::vector<view::StillResult> stills = view::renderStills(chromium, page, requests);
  for (const view::StillResult& r : stills)
    if (!r.ok) {
      job.note = r.error;
      return;
    }
  st.log.progress.throwIfCancelled();
  OutputFolder folder(job.folder, job.key);
  for (const view::PageFile& f : page) folder.write("page/" + f.name, f.bytes);
  folder.write("scene.png", stills[0].png);
  folder.write("paths.png", stills[1].png);
  json paths = json::array();
  for (const PicturePath& p : job.paths)
    paths.push_back({{"role", p.role},
                     {"weight", p.weight},
                     {"violation_fraction", p.violation_fraction},
                     {"length", p.length}});
  folder.write("manifest.json", json{{"format", "privmap-run-pictures"},
                                     {"inputs_hash", job.key.hex()},
                                     {"study", s.name},
                                     {"query", job.query},
                                     {"paths", std::move(paths)}}
                                        .dump(2) +
                                    "\n");
  folder.commit();
  job.drawn = true;
}

/// What a cached folder's manifest says of its query and paths.
void readCached(PictureJob& job) {
  const json m = json::parse(readFileOr(job.folder / "manifest.json", "{}"), nullptr, false);
  if (!m.is_object() || !m.contains("paths")) return;
  job.query = m.value("query", std::size_t{0});
  for (const json& p : m["paths"])
    job.paths.push_back({p.value("role", ""), p.value("weight", 1.0),
                         p.value("violation_fraction", 0.0), p.value("length", 0.0)});
}

std::string figureName(const PictureJob& job, const char* picture) {
  return job.sweep->study->name + "." + picture + ".png";
}

}  // namespace

void runPictureStage(RunState& st) {
  if (!st.options.pictures || st.sweeps.empty()) return;
  const std::optional<fs::path> chromium = view::findChromium();
  if (!chromium) {
    st.picture_note =
        "Chromium was not found at /usr/bin/chromium ($PRIVMAP_CHROMIUM names another); "
        "scripts/setup installs it";
    st.log.line("[picture] skipped: " + st.picture_note);
    return;
  }
  const ContentHash assets = view::viewerAssetsHash();
  fs::create_directories(st.root / "cache/pictures");
  for (const SweepJob& sweep : st.sweeps) {
    PictureJob& job = st.pictures.emplace_back();
    job.sweep = &sweep;
    Hasher h;
    h.string("privmap run pictures v1").hash(sweep.key).hash(assets).string(titleOf(*sweep.study));
    h.string(kScenePicture.query).string(kPathsPicture.query);
    job.key = h.digest();
    job.folder = st.root / "cache/pictures" / (sweep.study->name + "_" + key16(job.key));
  }
  std::size_t cached = 0;
  for (PictureJob& job : st.pictures) {
    const std::string name = job.sweep->study->name;
    const auto t0 = Clock::now();
    job.cached = recordedInputsHash(job.folder) == job.key.hex();
    if (job.cached) {
      readCached(job);
      job.drawn = true;
      ++cached;
    } else {
      drawPictures(st, job, *chromium);
      job.seconds = secondsSince(t0);
      st.log.line("[picture] " + name + ": " +
                  (job.drawn ? "query " + std::to_string(job.query) + ", drawn in " +
                                   fixed(job.seconds, 1) + " s"
                             : "not drawn: " + job.note));
    }
    if (!job.drawn) continue;
    for (const char* picture : {"scene", "paths"})
      writeFileAtomically(st.root / "figures" / figureName(job, picture),
                          readFileOr(job.folder / (std::string(picture) + ".png"), ""));
  }
  if (cached) st.log.line("[picture] " + std::to_string(cached) + " studies' pictures cached");
}

std::string picturesReport(const RunState& st) {
  if (st.pictures.empty() && st.picture_note.empty()) return {};
  std::string md = "\n## Pictures: what the camera sees\n\n";
  if (!st.picture_note.empty()) return md + "No pictures were drawn: " + st.picture_note + ".\n";
  md +=
      "Drawn by privmap's viewer page in headless Chromium. Per study: the scene with the "
      "camera's cone (pink, 42°, 2 m) at four poses along the agnostic path; then one query's "
      "violating, agnostic and preserving paths, each trace red where the camera sees a "
      "privacy region and blue where it does not, with cone snapshots along it. People the "
      "cone sees are drawn in their colour, the others grey. Open a study's `page/index.html` "
      "to play the paths.\n";
  for (const PictureJob& job : st.pictures) {
    const Study& s = *job.sweep->study;
    md += "\n### " + s.name + ": " + titleOf(s) + "\n\n";
    if (!job.drawn) {
      md += "Not drawn: " + job.note + ".\n";
      continue;
    }
    md += "![" + s.name + " scene](figures/" + figureName(job, "scene") + ")\n\n";
    md += "Query " + std::to_string(job.query) +
          ":\n\n| path | w | violation fraction | length |\n"
          "| --- | ---: | ---: | ---: |\n";
    for (const PicturePath& p : job.paths)
      md += "| " + p.role + " | " + numberText(p.weight) + " | " + fixed(p.violation_fraction, 4) +
            " | " + fixed(p.length, 3) + " |\n";
    md += "\n![" + s.name + " paths](figures/" + figureName(job, "paths") + ")\n\n";
    md += "Interactive: [" + fs::relative(job.folder / "page/index.html", st.root).string() + "](" +
          fs::relative(job.folder / "page/index.html", st.root).string() + ")\n";
  }
  return md;
}

}  // namespace privmap::batch::run
