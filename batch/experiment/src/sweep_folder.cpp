#include "privmap/experiment/sweep_folder.hpp"

#include <nlohmann/json.hpp>

#include "privmap/labels/label_settings.hpp"
#include "privmap/sweep/sweep_outputs.hpp"

namespace privmap::batch {

namespace {

using nlohmann::json;

json manifestJson(const SweepRun& run, const SweepOptions& o, const StageFolderInputs& in) {
  json manifest = stageManifest("privmap-sweep", 1, o, in,
                                {{"weights", o.weights},
                                 {"queries", o.queries},
                                 {"seed", o.seed},
                                 {"query_vertices", o.query_vertices},
                                 {"save_paths", o.save_paths},
                                 {"threads", o.threads},
                                 {"intervals",
                                  {{"method", stats::bootstrapMethod(1)},
                                   {"confidence", o.intervals.confidence},
                                   {"resamples", o.intervals.resamples},
                                   {"seed", o.intervals.seed}}}},
                                {{"solved", run.solved},
                                 {"unattached_queries", run.unattached},
                                 {"query_seconds", run.query_seconds},
                                 {"search_seconds", run.result.seconds}});
  if (!o.focus.whole())
    manifest["focus"] = {{"cameras", o.focus.cameras},
                         {"targets", o.focus.targets},
                         {"others_weight", o.focus.others_weight}};
  return manifest;
}

}  // namespace

ContentHash sweepInputsHash(const ContentHash& scene_file, const ContentHash& roadmap_checksum,
                            const ContentHash& labels_checksum, const SweepOptions& o) {
  Hasher h;
  h.string("privmap sweep v3");  // bump when runs.csv or summary.json change
  h.hash(scene_file).hash(roadmap_checksum).hash(labels_checksum);
  h.f64s(o.weights).u64(o.queries).u64(o.seed).u64(o.query_vertices).u64(o.save_paths);
  h.u64(o.intervals.resamples).f64(o.intervals.confidence).u64(o.intervals.seed);
  if (!o.focus.whole()) {  // unfocused sweeps keep their keys
    h.string("focus").u64(o.focus.cameras.size());
    for (const std::string& c : o.focus.cameras) h.string(c);
    h.u64(o.focus.targets.size());
    for (const std::string& t : o.focus.targets) h.string(t);
    h.f64(o.focus.others_weight);
  }
  return h.digest();
}

json sweepFolderSummary(const SweepRun& run, const LabelFile& labels,
                        const stats::BootstrapSettings& intervals) {
  return sweepSummary(run.result, labels.info.regions, labels.info.bundleRays() > 0, intervals);
}

json writeSweepFolder(OutputFolder& folder, const SweepRun& run, const SweepOptions& options,
                      const StageFolderInputs& in) {
  const LabelInfo& info = in.labels.info;
  const bool has_exposure = info.bundleRays() > 0;
  folder.write("runs.csv", runsCsv(run.result, info.regions, has_exposure));
  folder.write("timings.csv", timingsCsv(run.result));
  json summary = sweepFolderSummary(run, in.labels, options.intervals);
  folder.write("summary.json", summary.dump(2) + "\n");
  if (options.save_paths)
    folder.write("paths.jsonl", pathsJsonl(run.result, in.roadmap.graph, run.queries));
  folder.write("manifest.json", manifestJson(run, options, in).dump(2) + "\n");
  return summary;
}

}  // namespace privmap::batch
