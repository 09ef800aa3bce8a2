#include "privmap/experiment/crowd_study_folder.hpp"

#include <nlohmann/json.hpp>

#include "privmap/crowds/crowd_outputs.hpp"
#include "privmap/experiment/run_manifest.hpp"
#include "privmap/foundation/output_folder.hpp"
#include "privmap/labels/label_file.hpp"

namespace privmap::batch {

using nlohmann::json;

ContentHash crowdStudyInputsHash(const ContentHash& environment_file,
                                 const ContentHash& roadmap_checksum, const CrowdStudySettings& s) {
  Hasher h;
  h.string("privmap crowd study v3");  // bump when an output file or the crowds change
  h.hash(environment_file).hash(roadmap_checksum);
  const scenes::CrowdSpec& c = s.spec;
  h.f64(c.region.x_min).f64(c.region.x_max).f64(c.region.y_min).f64(c.region.y_max);
  h.f64(c.min_spacing).f64(c.height_min).f64(c.height_max).f64(c.privacy_radius);
  h.u64(c.face_point.has_value());
  if (c.face_point) h.f64(c.face_point->x()).f64(c.face_point->y());
  h.fileBytes(c.mesh);
  h.u64(s.sizes.size());
  for (const auto n : s.sizes) h.u64(n);
  h.u64(s.seeds.size());
  for (const auto seed : s.seeds) h.u64(seed);
  const CrowdInstanceSettings& i = s.instance;
  h.u64(i.rays).f64(i.label_resolution).f64s(i.weights).u64(i.queries).u64(i.query_seed);
  return h.digest();
}

namespace {

json crowdManifest(const json& manifest, const ContentHash& inputs,
                   const scenes::LoadedScene& environment, const ContentHash& environment_file,
                   const std::string& group, const roadmap::Roadmap& roadmap,
                   const CrowdStudySettings& settings, const CrowdStudyResult& study) {
  json m = manifestHeader("privmap-crowd-study", 1);
  m.update(manifest);
  m["inputs_hash"] = inputs.hex();
  m["group"] = group;
  m["inputs"] = {
      {"environment",
       {{"path", environment.scene.file.string()}, {"file_hash", environment_file.hex()}}},
      {"roadmap",
       {{"checksum", roadmap.checksum.hex()},
        {"vertices", roadmap.graph.vertexCount()},
        {"edges", roadmap.graph.edgeCount()}}}};
  m["settings"] = {{"sizes", settings.sizes},
                   {"seeds", settings.seeds},
                   {"rays", settings.instance.rays},
                   {"resolution", settings.instance.label_resolution},
                   {"weights", settings.instance.weights},
                   {"queries", settings.instance.queries},
                   {"query_seed", settings.instance.query_seed}};
  m["results"] = {{"instances", study.summary.instances},
                  {"runs", study.summary.runs},
                  {"solved", study.summary.solved},
                  {"envelope_seconds", study.summary.envelope_seconds},
                  {"seconds", study.summary.seconds}};
  return m;
}

}  // namespace

std::string crowdLabelFileName(const CrowdInstanceResult& i, const CrowdLabelFile& f) {
  return "labels/" + std::to_string(i.size) + "_" + std::to_string(i.seed) +
         (f.info.visibility.occlusion ? "_occlusion" : "_no_occlusion") + ".labels";
}

void writeCrowdStudyFolder(OutputFolder& out, const CrowdStudyResult& study,
                           const scenes::LoadedScene& environment,
                           const ContentHash& environment_file, const std::string& group,
                           const roadmap::Roadmap& roadmap, const CrowdStudySettings& settings,
                           const json& manifest) {
  const ContentHash inputs = crowdStudyInputsHash(environment_file, roadmap.checksum, settings);
  for (const CrowdInstanceResult& i : study.instances)
    for (const CrowdLabelFile& f : i.labels)
      out.write(crowdLabelFileName(i, f), serializeLabels(f.info, f.labels));
  out.write("runs.csv", crowdRunsCsv(study.instances));
  out.write("instances.csv", crowdInstancesCsv(study.instances));
  out.write("summary.json", crowdSummaryJson(study.instances, settings).dump(2) + "\n");
  out.write("manifest.json", crowdManifest(manifest, inputs, environment, environment_file, group,
                                           roadmap, settings, study)
                                     .dump(2) +
                                 "\n");
}

CrowdStudySummary writeCrowdStudy(const scenes::LoadedScene& environment,
                                  const ContentHash& environment_file, const std::string& group,
                                  const roadmap::Roadmap& roadmap,
                                  const CrowdStudySettings& settings,
                                  const std::filesystem::path& folder, const json& manifest,
                                  const std::function<void(const std::string&)>& log,
                                  const Progress& progress) {
  OutputFolder out(folder, crowdStudyInputsHash(environment_file, roadmap.checksum, settings));
  const CrowdStudyResult study =
      runCrowdStudy(environment, group, roadmap, settings, log, progress);
  writeCrowdStudyFolder(out, study, environment, environment_file, group, roadmap, settings,
                        manifest);
  out.commit();
  return study.summary;
}

}  // namespace privmap::batch
