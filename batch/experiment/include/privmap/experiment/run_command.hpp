#pragma once
// `privmap run EXPERIMENT.yaml`: every stage of every study of an experiment — roadmaps, edge
// labels, weight sweeps, figures, report — each cached by the hashes of its inputs.
//
// The output folder (default out/<experiment name>):
//   cache/roadmaps/<scene>_<group>_<key>.roadmap   one per distinct (scene validity, settings)
//   cache/labels/<scene>_<group>_<key>.labels      one per distinct (roadmap, visibility)
//   cache/sweeps/<study>_<key>/                    a sweep folder per distinct sweep
//   studies/<study>                                a link to the study's current sweep folder
//   figures/<study>.png|pdf, figures/overview.png|pdf   (when /usr/bin/python3 can plot)
//   cache/pictures/<study>_<key>/, figures/<study>.scene.png|.paths.png   (pictures, Chromium)
//   report.md, run.json
// A stage whose output already exists for the same key is skipped ("cached"): a rerun with
// nothing changed does no work; a changed weight reruns only that study's sweep; a changed
// crowd (people are obstacles) rebuilds its roadmap and relabels. Cached files are content
// addressed and never replaced, so the results of an earlier version of the experiment stay in
// cache/. A failure keeps every finished stage. Independent studies run concurrently as TBB
// tasks that share the same thread pool (no oversubscription).

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>

namespace privmap::batch {

struct RunOptions {
  std::filesystem::path experiment;
  std::filesystem::path output;  ///< empty: out/<experiment name>
  std::size_t threads = 0;       ///< 0: all cores
  bool plots = true;             ///< draw figures when Python can
  /// Also draw each study's scene and paths through the viewer in headless Chromium (seconds
  /// per picture, so off unless asked: the command line asks unless --no-plots).
  bool pictures = false;
  std::string command;  ///< the command line, for run.json
  /// Polled between chunks of work by every stage: true stops the run (Cancelled); every
  /// finished stage stays cached.
  std::function<bool()> cancelled;
};

struct RunSummary {
  std::size_t studies = 0;
  std::size_t stages_run = 0, stages_cached = 0;
  double seconds = 0.0;
  std::filesystem::path report;
};

/// Runs the experiment; stage lines go to `log` (stderr in the CLI), the final summary line to
/// `out`. InputError for a bad experiment, scene, or an output folder that belongs to something
/// else.
RunSummary runExperiment(const RunOptions& options, std::ostream& out, std::ostream& log);

}  // namespace privmap::batch
