#include "run_replicates.hpp"

#include <tbb/task_group.h>

#include "privmap/experiment/run_manifest.hpp"
#include "privmap/foundation/output_folder.hpp"
#include "privmap/foundation/stopwatch.hpp"
#include "privmap/foundation/text_format.hpp"
#include "privmap/labels/label_settings.hpp"
#include "run_state.hpp"

namespace privmap::batch::run {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::vector<ReplicateRuns> replicateRuns(const ReplicateJob& job) {
  std::vector<ReplicateRuns> runs;
  for (const SweepJob* sweep : job.sweeps)
    runs.push_back({sweep->options.output / "runs.csv", sweep->roadmap_seed, sweep->query_seed});
  return runs;
}

void runJob(ReplicateJob& job, const fs::path& root, StageContext& log) {
  const auto t0 = Clock::now();
  const std::string& name = job.study->name;
  if (recordedInputsHash(job.folder) == job.key.hex()) {
    job.cached = true;
    log.line("[replicates] " + name + ": cached");
    return;
  }
  const std::vector<ReplicateRuns> runs = replicateRuns(job);
  const RunTable table = readReplicateRuns(runs, job.study->weights, job.regions);
  OutputFolder folder(job.folder, job.key);
  folder.write("runs.csv", pooledRunsCsv(runs));
  folder.write("summary.json",
               runTableSummary(table, job.regions, job.has_exposure, job.intervals).dump(2) + "\n");
  json replicates = json::array();
  for (const SweepJob* sweep : job.sweeps)
    replicates.push_back({{"roadmap_seed", sweep->roadmap_seed},
                          {"query_seed", sweep->query_seed},
                          {"sweep", fs::relative(sweep->options.output, root).string()},
                          {"sweep_inputs_hash", sweep->key.hex()}});
  json manifest = manifestHeader("privmap-replicates", 1);
  manifest.update({{"inputs_hash", job.key.hex()},
                   {"study", name},
                   {"roadmaps", job.study->replicates.roadmaps},
                   {"query_seeds", job.study->replicates.queries},
                   {"replicates", std::move(replicates)},
                   {"intervals", intervalsJson(table, job.intervals)}});
  folder.write("manifest.json", manifest.dump(2) + "\n");
  folder.commit();
  job.seconds = secondsSince(t0);
  log.line("[replicates] " + name + ": " + std::to_string(job.sweeps.size()) + " sweeps (" +
           std::to_string(job.study->replicates.roadmaps) + " roadmaps x " +
           std::to_string(job.study->replicates.queries) + " query seeds), " +
           std::to_string(table.rows()) + " queries pooled in " + fixed(job.seconds, 1) + " s -> " +
           job.folder.string());
}

const ReplicateJob* replicateJobOf(const RunState& st, const Study& s) {
  for (const ReplicateJob& job : st.replicates)
    if (job.study == &s) return &job;
  return nullptr;
}

}  // namespace

std::vector<std::uint64_t> replicateRoadmapSeeds(const Study& s) {
  std::vector<std::uint64_t> seeds;
  for (std::size_t i = 0; i < s.replicates.roadmaps; ++i) seeds.push_back(s.roadmap.seed + i);
  return seeds;
}

void planReplicates(RunState& st, std::size_t index, const SweepJob& base) {
  const Study& s = st.experiment.studies[index];
  if (s.replicates.count() <= 1) return;
  ReplicateJob& pool = st.replicates.emplace_back();
  pool.study = &s;
  pool.intervals = st.experiment.intervals;
  const LabelInfo& info = base.labels->labels->info;
  pool.regions = info.regions;
  pool.has_exposure = info.bundleRays() > 0;
  Hasher h;
  h.string("privmap run replicates v1");
  h.u64(pool.intervals.resamples).f64(pool.intervals.confidence).u64(pool.intervals.seed);
  for (std::size_t i = 0; i < s.replicates.roadmaps; ++i)
    for (std::size_t j = 0; j < s.replicates.queries; ++j) {
      const SweepJob* sweep = &base;
      if (i || j) {
        SweepJob& job = st.replicate_sweeps.emplace_back(base);
        job.labels = st.replicate_labels[index][i];
        job.roadmap_seed = s.roadmap.seed + i;
        job.query_seed = s.seed + j;
        SweepOptions& o = job.options;
        o.roadmap = job.labels->roadmap->file;
        o.labels = job.labels->file;
        o.seed = job.query_seed;
        o.command = st.options.command + "  # study " + s.name + " replicate roadmap seed " +
                    std::to_string(job.roadmap_seed) + ", query seed " +
                    std::to_string(job.query_seed);
        job.key = sweepInputsHash(st.scenes.at(s.scene).file_hash, job.labels->roadmap->checksum,
                                  job.labels->checksum, o);
        o.output = st.root / "cache/sweeps" / (s.name + "_" + key16(job.key));
        sweep = &job;
      }
      pool.sweeps.push_back(sweep);
      h.hash(sweep->key).u64(sweep->roadmap_seed).u64(sweep->query_seed);
    }
  pool.key = h.digest();
  pool.folder = st.root / "cache/replicates" / (s.name + "_" + key16(pool.key));
}

void runReplicateStage(RunState& st) {
  tbb::task_group tasks;
  for (ReplicateJob& job : st.replicates) tasks.run([&] { runJob(job, st.root, st.log); });
  tasks.wait();
  for (const ReplicateJob& job : st.replicates) linkStudy(st.root, job.study->name, job.folder);
}

fs::path studyResultFolder(const RunState& st, const Study& s) {
  if (const ReplicateJob* job = replicateJobOf(st, s)) return job->folder;
  for (const SweepJob& job : st.sweeps)
    if (job.study == &s) return job.options.output;
  return {};
}

std::vector<ReplicateRuns> studyRuns(const RunState& st, const Study& s) {
  if (const ReplicateJob* job = replicateJobOf(st, s)) return replicateRuns(*job);
  for (const SweepJob& job : st.sweeps)
    if (job.study == &s)
      return {{job.options.output / "runs.csv", job.roadmap_seed, job.query_seed}};
  return {};
}

ContentHash studyResultKey(const RunState& st, const Study& s) {
  if (const ReplicateJob* job = replicateJobOf(st, s)) return job->key;
  for (const SweepJob& job : st.sweeps)
    if (job.study == &s) return job.key;
  return {};
}

json replicateStageJson(const RunState& st, const Study& s) {
  const ReplicateJob* job = replicateJobOf(st, s);
  if (!job) return nullptr;
  json sweeps = json::array();
  for (const SweepJob* sweep : job->sweeps) {
    json entry =
        stageJson(st.root, sweep->options.output, sweep->key, sweep->cached, sweep->seconds);
    entry["roadmap_seed"] = sweep->roadmap_seed;
    entry["query_seed"] = sweep->query_seed;
    sweeps.push_back(std::move(entry));
  }
  return {{"sweeps", std::move(sweeps)},
          {"pooled", stageJson(st.root, job->folder, job->key, job->cached, job->seconds)}};
}

void countReplicateStages(const RunState& st, RunSummary& summary) {
  const auto count = [&](bool cached) { (cached ? summary.stages_cached : summary.stages_run)++; };
  for (const SweepJob& job : st.replicate_sweeps) count(job.cached);
  for (const ReplicateJob& job : st.replicates) count(job.cached);
}

}  // namespace privmap::batch::run
