#include "privmap/batch/crowd_study.hpp"

#include <chrono>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "privmap/batch/label_file.hpp"
#include "privmap/batch/output_folder.hpp"
#include "privmap/batch/run_manifest.hpp"
#include "privmap/batch/statistics.hpp"
#include "privmap/batch/stopwatch.hpp"
#include "privmap/batch/text_format.hpp"

namespace privmap::batch {

namespace {

using nlohmann::json;


struct InstanceRuns {
  CrowdInstanceStats stats;
  std::vector<CrowdRun> runs;
};

std::string runsCsv(const std::vector<InstanceRuns>& instances) {
  std::string out =
      "crowd_size,crowd_seed,query,weight,planner,solved,length,length_ratio,violation_fraction,"
      "violation_fraction_unoccluded,overestimate,exposure,path_vertices,ends_in_view\n";
  for (const InstanceRuns& i : instances)
    for (const CrowdRun& r : i.runs) {
      out += std::to_string(i.stats.size) + ',' + std::to_string(i.stats.seed) + ',' +
             std::to_string(r.query) + ',';
      appendNumber(out, r.weight);
      out += r.planned_with_occlusion ? ",occlusion" : ",no_occlusion";
      out += r.solved ? ",1" : ",0";
      const double missing = std::nan("");
      const auto value = [&](double v) { return r.solved ? v : missing; };
      appendCsvField(out, value(r.length));
      appendCsvField(out, value(r.length_ratio));
      appendCsvField(out, value(r.violation_fraction));
      appendCsvField(out, value(r.violation_fraction_unoccluded));
      appendCsvField(out, value(r.violation_fraction_unoccluded - r.violation_fraction));
      appendCsvField(out, value(r.exposure));
      out += ',';
      if (r.solved) out += std::to_string(r.path_vertices);
      out += ',' + std::to_string(r.ends_in_view) + '\n';
    }
  return out;
}

std::string instancesCsv(const std::vector<InstanceRuns>& instances) {
  std::string out =
      "crowd_size,crowd_seed,people,blocked_edges,blocked_fraction,checked_edges,labelled_edges,"
      "mask_seconds,label_seconds,segments,rays_traced,violating_length_fraction,"
      "violating_length_fraction_unoccluded\n";
  for (const InstanceRuns& i : instances) {
    const CrowdInstanceStats& s = i.stats;
    out += std::to_string(s.size) + ',' + std::to_string(s.seed) + ',' + std::to_string(s.people) +
           ',' + std::to_string(s.blocked_edges);
    appendCsvField(out, static_cast<double>(s.blocked_edges) /
                   static_cast<double>(std::max<std::size_t>(1, s.edges)));
    out += ',' + std::to_string(s.checked_edges) + ',' + std::to_string(s.labelled_edges);
    appendCsvField(out, s.mask_seconds);
    appendCsvField(out, s.label_seconds);
    out += ',' + std::to_string(s.segments) + ',' + std::to_string(s.rays_traced);
    appendCsvField(out, s.violating_length_fraction);
    appendCsvField(out, s.violating_length_fraction_unoccluded);
    out += '\n';
  }
  return out;
}

json summaryJson(const std::vector<InstanceRuns>& instances, const CrowdStudySettings& settings) {
  // (size, weight, planner) → samples over seeds and queries.
  struct Cell {
    std::vector<double> fraction, length, overestimate, ratio;
    std::size_t solved = 0, total = 0;
  };
  std::map<std::tuple<std::size_t, std::size_t, bool>, Cell> cells;
  for (const InstanceRuns& i : instances)
    for (const CrowdRun& r : i.runs) {
      const auto w = static_cast<std::size_t>(
          std::find(settings.instance.weights.begin(), settings.instance.weights.end(), r.weight) -
          settings.instance.weights.begin());
      Cell& c = cells[{i.stats.size, w, r.planned_with_occlusion}];
      ++c.total;
      if (!r.solved) continue;
      ++c.solved;
      c.fraction.push_back(r.violation_fraction);
      c.length.push_back(r.length);
      c.overestimate.push_back(r.violation_fraction_unoccluded - r.violation_fraction);
      c.ratio.push_back(r.length_ratio);
    }
  json rows = json::array();
  for (const std::size_t size : settings.sizes)
    for (std::size_t w = 0; w < settings.instance.weights.size(); ++w)
      for (const bool occlusion : {true, false}) {
        const Cell& c = cells[{size, w, occlusion}];
        rows.push_back({{"crowd_size", size},
                        {"weight", settings.instance.weights[w]},
                        {"planner", occlusion ? "occlusion" : "no_occlusion"},
                        {"solved", c.solved},
                        {"runs", c.total},
                        {"violation_fraction", toJson(describe(c.fraction))},
                        {"overestimate", toJson(describe(c.overestimate))},
                        {"length", toJson(describe(c.length))},
                        {"length_ratio", toJson(describe(c.ratio))}});
      }
  json per_instance = json::array();
  for (const InstanceRuns& i : instances)
    per_instance.push_back({{"crowd_size", i.stats.size},
                            {"crowd_seed", i.stats.seed},
                            {"violating_length_fraction", i.stats.violating_length_fraction},
                            {"violating_length_fraction_unoccluded",
                             i.stats.violating_length_fraction_unoccluded}});
  return {{"format", "privmap-crowd-summary"},
          {"version", 1},
          {"sizes", settings.sizes},
          {"seeds", settings.seeds},
          {"weights", settings.instance.weights},
          {"cells", std::move(rows)},
          {"instances", std::move(per_instance)}};
}

}  // namespace

ContentHash crowdStudyInputsHash(const ContentHash& environment_file,
                                 const ContentHash& roadmap_checksum,
                                 const CrowdStudySettings& s) {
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

CrowdStudySummary runCrowdStudy(const LoadedScene& environment, const std::string& group,
                                const roadmap::Roadmap& roadmap,
                                const CrowdStudySettings& settings,
                                const std::filesystem::path& folder, const json& manifest,
                                const std::function<void(const std::string&)>& log) {
  const auto start = Clock::now();
  Hasher file;
  file.fileBytes(environment.scene.file);
  const ContentHash inputs = crowdStudyInputsHash(file.digest(), roadmap.checksum, settings);
  OutputFolder out(folder, inputs);

  CrowdStudySummary summary;
  const roadmap::ConfigurationChecker checker = environment.checker(group);
  const EdgeEnvelopes envelopes =
      edgeEnvelopes(roadmap.graph, checker, roadmap.info.resolution,
                    settings.instance.label_resolution, settings.instance.threads);
  summary.envelope_seconds = secondsSince(start);

  std::vector<InstanceRuns> instances;
  for (const std::size_t size : settings.sizes)
    for (const std::uint64_t seed : settings.seeds) {
      scenes::CrowdSpec spec = settings.spec;
      spec.count = size;
      spec.seed = seed;
      InstanceRuns i;
      std::vector<CrowdLabelFile> files;
      i.runs = runCrowdInstance(environment, group, roadmap, envelopes, spec, settings.instance,
                                i.stats, &files);
      // The crowd's labels, its blocked edges with them: labels/<people>_<seed>_<model>.labels.
      for (const CrowdLabelFile& f : files)
        out.write("labels/" + std::to_string(size) + "_" + std::to_string(seed) +
                      (f.info.visibility.occlusion ? "_occlusion" : "_no_occlusion") + ".labels",
                  serializeLabels(f.info, f.labels));
      std::size_t solved = 0;
      for (const CrowdRun& r : i.runs) solved += r.solved;
      summary.runs += i.runs.size();
      summary.solved += solved;
      if (log)
        log(std::to_string(size) + " people (seed " + std::to_string(seed) + "): " +
            std::to_string(i.stats.blocked_edges) + " edges blocked, " +
            std::to_string(i.stats.labelled_edges) + " labelled, " + std::to_string(solved) + "/" +
            std::to_string(i.runs.size()) + " solved, mask " + fixed(i.stats.mask_seconds, 2) +
            " s, labels " + fixed(i.stats.label_seconds, 2) + " s");
      instances.push_back(std::move(i));
    }
  summary.instances = instances.size();
  summary.seconds = secondsSince(start);

  json m = manifest;
  m["format"] = "privmap-crowd-study";
  m["version"] = 1;
  m["inputs_hash"] = inputs.hex();
  m["created"] = utcNow();
  m["group"] = group;
  m["inputs"] = {{"environment", {{"path", environment.scene.file.string()},
                                  {"file_hash", file.digest().hex()}}},
                 {"roadmap", {{"checksum", roadmap.checksum.hex()},
                              {"vertices", roadmap.graph.vertexCount()},
                              {"edges", roadmap.graph.edgeCount()}}}};
  m["settings"] = {{"sizes", settings.sizes},
                   {"seeds", settings.seeds},
                   {"rays", settings.instance.rays},
                   {"resolution", settings.instance.label_resolution},
                   {"weights", settings.instance.weights},
                   {"queries", settings.instance.queries},
                   {"query_seed", settings.instance.query_seed}};
  m["results"] = {{"instances", summary.instances},
                  {"runs", summary.runs},
                  {"solved", summary.solved},
                  {"envelope_seconds", summary.envelope_seconds},
                  {"seconds", summary.seconds}};
  m["build"] = buildInfo();
  m["machine"] = machineInfo();
  out.write("runs.csv", runsCsv(instances));
  out.write("instances.csv", instancesCsv(instances));
  out.write("summary.json", summaryJson(instances, settings).dump(2) + "\n");
  out.write("manifest.json", m.dump(2) + "\n");
  out.commit();
  return summary;
}

}  // namespace privmap::batch
