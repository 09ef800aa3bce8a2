#include "privmap/audit/audit_outputs.hpp"

#include <cmath>
#include <optional>

#include "privmap/foundation/text_format.hpp"

namespace privmap::batch {

namespace {

using nlohmann::json;

double orNan(const std::optional<double>& v) { return v ? *v : std::nan(""); }
double orNan(const std::optional<std::size_t>& v) {
  return v ? static_cast<double>(*v) : std::nan("");
}
json orNull(const std::optional<double>& v) { return v ? json(*v) : json(); }
json orNull(const std::optional<std::size_t>& v) { return v ? json(*v) : json(); }

/// An interval's ends in signed weights, as [from, to] (NaN when empty): w ≥ 1 as is, the
/// violating side from −to to −from.
std::pair<double, double> signedEnds(const WeightInterval& w, bool violating) {
  if (w.empty()) return {std::nan(""), std::nan("")};
  return violating ? std::pair{-w.to, -w.from} : std::pair{w.from, w.to};
}

json intervalJson(const WeightInterval& w, bool violating) {
  if (w.empty()) return json();
  const auto [from, to] = signedEnds(w, violating);
  return json::array({from, to});
}

const char* kIntervalColumns[] = {"optimal_preserving", "optimal_violating", "near_preserving",
                                  "near_violating"};

json fitJson(const WeightFit& f) {
  return {{"verdict", verdictName(f.verdict)},
          {"epsilon", f.epsilon},
          {"best_weight", f.best_weight},
          {"best_gap", f.best_gap},
          {"agnostic_gap", f.agnostic_gap},
          {"optimal_weights",
           {{"preserving", intervalJson(f.optimal_preserving, false)},
            {"violating", intervalJson(f.optimal_violating, true)}}},
          {"near_optimal_weights",
           {{"preserving", intervalJson(f.near_preserving, false)},
            {"violating", intervalJson(f.near_violating, true)}}}};
}

}  // namespace

std::string auditCsv(const std::vector<TrajectoryAudit>& audits,
                     const std::vector<std::string>& regions,
                     const std::vector<std::string>& cameras, bool with_roadmap) {
  const bool timed = !audits.empty() && audits.front().labels.duration.has_value();
  std::string out =
      "trajectory,waypoints,valid,invalid_waypoint,invalid_motion,length,violation,"
      "violation_fraction,exposure,duration,violating_time";
  if (with_roadmap) {
    out +=
        ",solved,agnostic_length,agnostic_violation_fraction,length_ratio,hull_vertices,"
        "front_paths,least_violation,excess_violation,verdict,best_weight,best_gap,agnostic_gap";
    for (const char* c : kIntervalColumns) out += std::string(",") + c + "_from," + c + "_to";
  }
  for (const std::string& r : regions) out += ",seen_" + r;
  if (timed)
    for (const std::string& r : regions) out += ",seen_time_" + r;
  for (const std::string& c : cameras) {
    out += ",violation_by_" + c;
    for (const std::string& r : regions) out += ",seen_" + r + "_by_" + c;
  }
  if (with_roadmap) {
    out += ",suspected_target";
    for (const std::string& r : regions)
      for (const char* c :
           {"seen_fraction_", "verdict_", "best_weight_", "best_gap_", "near_preserving_from_",
            "near_preserving_to_", "near_violating_from_", "near_violating_to_"})
        out += "," + (c + r);
  }
  out += '\n';
  for (const TrajectoryAudit& a : audits) {
    const TrajectoryLabels& l = a.labels;
    out += a.name + "," + std::to_string(a.waypoints) + "," + (a.validity.valid ? "1" : "0");
    appendCsvField(out, orNan(a.validity.invalid_waypoint));
    appendCsvField(out, orNan(a.validity.invalid_motion));
    for (const double v : {l.length, l.violation, l.violationFraction(), l.exposure})
      appendCsvField(out, v);
    appendCsvField(out, orNan(l.duration));
    appendCsvField(out, orNan(l.violating_time));
    if (with_roadmap) {
      const RoadmapComparison& c = *a.roadmap;
      const WeightFit& f = c.fit;
      const double nan = std::nan("");
      out += c.solved ? ",1" : ",0";
      appendCsvField(out, c.solved ? c.agnostic_length : nan);
      appendCsvField(out, c.solved ? c.agnostic_violation / c.agnostic_length : nan);
      appendCsvField(out, c.solved ? c.length_ratio : nan);
      out += "," + std::to_string(c.hull_vertices) + "," + std::to_string(c.front_paths);
      appendCsvField(out, orNan(c.least_violation));
      appendCsvField(out, orNan(c.excess_violation));
      out += c.solved ? "," + std::string(verdictName(f.verdict)) : ",";
      for (const double v : {f.best_weight, f.best_gap, f.agnostic_gap})
        appendCsvField(out, c.solved ? v : nan);
      const WeightInterval* sides[] = {&f.optimal_preserving, &f.optimal_violating,
                                       &f.near_preserving, &f.near_violating};
      for (int k = 0; k < 4; ++k) {
        const auto [from, to] = c.solved ? signedEnds(*sides[k], k % 2 == 1) : std::pair{nan, nan};
        appendCsvField(out, from);
        appendCsvField(out, to);
      }
    }
    for (const RegionExposure& r : l.regions) appendCsvField(out, r.seen_length);
    if (timed)
      for (const RegionExposure& r : l.regions) appendCsvField(out, orNan(r.seen_time));
    for (const CameraExposure& c : l.cameras) {
      appendCsvField(out, c.violation);
      for (const double seen : c.seen) appendCsvField(out, seen);
    }
    if (with_roadmap) {
      const RoadmapComparison& c = *a.roadmap;
      out += "," + (c.target ? regions[*c.target] : std::string());
      for (std::size_t r = 0; r < regions.size(); ++r) {
        if (r >= c.people.size()) {
          out += ",,,,,,,,";  // not solved, or labels without sightings
          continue;
        }
        const PersonFit& p = c.people[r];
        appendCsvField(out, p.seen_fraction);
        out += "," + std::string(verdictName(p.fit.verdict));
        appendCsvField(out, p.fit.best_weight);
        appendCsvField(out, p.fit.best_gap);
        for (const auto& [w, violating] :
             {std::pair{&p.fit.near_preserving, false}, std::pair{&p.fit.near_violating, true}}) {
          const auto [from, to] = signedEnds(*w, violating);
          appendCsvField(out, from);
          appendCsvField(out, to);
        }
      }
    }
    out += '\n';
  }
  return out;
}

json auditJson(const TrajectoryAudit& a, const std::vector<std::string>& regions,
               const std::vector<std::string>& cameras) {
  const TrajectoryLabels& l = a.labels;
  json people = json::object();
  for (std::size_t r = 0; r < regions.size(); ++r) {
    json intervals = json::array();
    for (const ViewInterval& v : l.regions[r].intervals) {
      json i = {{"from_waypoint", v.from}, {"to_waypoint", v.to}, {"length", v.length}};
      if (v.from_time) i.update({{"from_time", *v.from_time}, {"to_time", *v.to_time}});
      intervals.push_back(std::move(i));
    }
    people[regions[r]] = {{"seen_length", l.regions[r].seen_length},
                          {"seen_time", orNull(l.regions[r].seen_time)},
                          {"in_view", std::move(intervals)}};
  }
  json j = {{"trajectory", a.name},
            {"waypoints", a.waypoints},
            {"valid", a.validity.valid},
            {"invalid_waypoint", orNull(a.validity.invalid_waypoint)},
            {"invalid_motion", orNull(a.validity.invalid_motion)},
            {"length", l.length},
            {"violation", l.violation},
            {"unseen", l.unseen},
            {"violation_fraction", l.violationFraction()},
            {"exposure", l.exposure},
            {"duration", orNull(l.duration)},
            {"violating_time", orNull(l.violating_time)},
            {"regions", std::move(people)}};
  json by_camera = json::object();
  for (std::size_t c = 0; c < cameras.size() && c < l.cameras.size(); ++c) {
    json seen = json::object();
    for (std::size_t r = 0; r < regions.size(); ++r) seen[regions[r]] = l.cameras[c].seen[r];
    by_camera[cameras[c]] = {{"violation", l.cameras[c].violation}, {"seen", std::move(seen)}};
  }
  j["cameras"] = std::move(by_camera);
  if (a.roadmap) {
    const RoadmapComparison& c = *a.roadmap;
    json r = {{"solved", c.solved}};
    if (c.solved) {
      r.update({{"agnostic_length", c.agnostic_length},
                {"agnostic_violation", c.agnostic_violation},
                {"length_ratio", c.length_ratio},
                {"hull_vertices", c.hull_vertices},
                {"front_paths", c.front_paths},
                {"least_violation", orNull(c.least_violation)},
                {"excess_violation", orNull(c.excess_violation)}});
      r.update(fitJson(c.fit));
      json alone = json::object();
      for (std::size_t p = 0; p < regions.size() && p < c.people.size(); ++p) {
        json one = {{"seen_length", c.people[p].seen_length},
                    {"seen_fraction", c.people[p].seen_fraction}};
        one.update(fitJson(c.people[p].fit));
        alone[regions[p]] = std::move(one);
      }
      r["people"] = std::move(alone);
      r["suspected_target"] = c.target ? json(regions[*c.target]) : json();
    }
    j["roadmap"] = std::move(r);
  }
  return j;
}

}  // namespace privmap::batch
