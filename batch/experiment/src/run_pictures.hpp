#pragma once
// The picture stage of `privmap run`: for every weight study, what its camera sees, drawn by
// the viewer page (privmap/view/viewer_page.hpp) and screenshotted by headless Chromium:
//  - <study>.scene.png: the scene with the cone at a few poses along the agnostic path (the
//    paper's Fig. 2, top row);
//  - <study>.paths.png: one representative query's violating, agnostic and preserving paths
//    side by side, each with its trace coloured by violation and cone snapshots along it (the
//    paper's Fig. 3).
// The paths are not kept by the sweep: the stage draws the study's queries again and answers
// them with the library's search on the cached labels, at the study's most negative weight (or
// −5), 1 and its largest weight (or 5). The representative query is the one whose violating
// path violates most beyond its preserving path, both ends out of view, all three solved.
//
// Each study's pictures and page live in cache/pictures/<study>_<key>/ (an OutputFolder keyed
// by the sweep's key, the study's title and the page's assets), copied into figures/. Without
// Chromium the stage says so once and draws nothing; a picture that fails is reported and the
// run goes on. Pictures are not stages of run.json: the rest of the run is the same with or
// without them.

#include <filesystem>
#include <string>
#include <vector>

#include "privmap/foundation/content_hash.hpp"

namespace privmap::batch::run {

struct RunState;
struct SweepJob;

/// One path shown in a study's pictures, as the report lists it.
struct PicturePath {
  std::string role;  ///< "violating", "agnostic", "preserving"
  double weight = 1.0;
  double violation_fraction = 0.0, length = 0.0;
};

struct PictureJob {
  const SweepJob* sweep = nullptr;
  ContentHash key;
  std::filesystem::path folder;  ///< cache/pictures/<study>_<key16>
  bool cached = false, drawn = false;
  std::string note;  ///< why there are no pictures (empty when drawn)
  std::size_t query = 0;
  std::vector<PicturePath> paths;
  double seconds = 0.0;
};

/// Draws (or finds cached) the pictures of every weight study, when the run draws pictures
/// (RunOptions::pictures) and Chromium is there.
void runPictureStage(RunState& st);

/// report.md's "Pictures" section (empty when the run draws none).
std::string picturesReport(const RunState& st);

}  // namespace privmap::batch::run
