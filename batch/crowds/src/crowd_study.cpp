#include "privmap/crowds/crowd_study.hpp"

#include <map>

#include "privmap/crowds/nested_crowd.hpp"
#include "privmap/foundation/stopwatch.hpp"
#include "privmap/foundation/text_format.hpp"

namespace privmap::batch {

namespace {

std::string instanceLine(const CrowdInstanceResult& i, std::size_t solved) {
  return std::to_string(i.size) + " people (seed " + std::to_string(i.seed) +
         "): " + std::to_string(i.stats.blocked_edges) + " edges blocked, " +
         std::to_string(i.stats.labelled_edges) + " labelled, " + std::to_string(solved) + "/" +
         std::to_string(i.runs.size()) + " solved, mask " + fixed(i.stats.mask_seconds, 2) +
         " s, labels " + fixed(i.stats.label_seconds, 2) + " s";
}

}  // namespace

CrowdStudyResult runCrowdStudy(const scenes::LoadedScene& environment, const std::string& group,
                               const roadmap::Roadmap& roadmap, const CrowdStudySettings& settings,
                               const std::function<void(const std::string&)>& log,
                               const Progress& progress) {
  const auto start = Clock::now();
  CrowdStudyResult study;
  const roadmap::ConfigurationChecker checker = environment.checker(group);
  const EdgeEnvelopes envelopes =
      edgeEnvelopes(roadmap.graph, checker, roadmap.info.resolution,
                    settings.instance.label_resolution, settings.instance.threads);
  study.summary.envelope_seconds = secondsSince(start);

  // Per seed, the largest crowd so far: sizes run in the order given, so ascending sizes grow
  // each seed's crowd step by step.
  std::map<std::uint64_t, CrowdLayer> layers;
  progress.start("crowds", settings.sizes.size() * settings.seeds.size());
  for (const std::size_t size : settings.sizes)
    for (const std::uint64_t seed : settings.seeds) {
      scenes::CrowdSpec spec = settings.spec;
      spec.count = size;
      spec.seed = seed;
      CrowdInstanceResult& i = study.instances.emplace_back();
      i.size = size;
      i.seed = seed;
      CrowdLayer* layer = settings.reuse_smaller_crowds ? &layers[seed] : nullptr;
      i.runs = runCrowdInstance(environment, group, roadmap, envelopes, spec, settings.instance,
                                i.stats, &i.labels, layer);
      std::size_t solved = 0;
      for (const CrowdRun& r : i.runs) solved += r.solved;
      study.summary.runs += i.runs.size();
      study.summary.solved += solved;
      if (log) log(instanceLine(i, solved));
      progress.step();
      progress.throwIfCancelled();
    }
  progress.finish();
  study.summary.instances = study.instances.size();
  study.summary.seconds = secondsSince(start);
  return study;
}

}  // namespace privmap::batch
