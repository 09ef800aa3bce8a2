#include "privmap/audit/trajectory_audit.hpp"

#include <tbb/parallel_for.h>

#include <sstream>
#include <utility>

#include "privmap/foundation/text_format.hpp"
#include "privmap/foundation/thread_arena.hpp"
#include "privmap/fronts/trade_offs.hpp"
#include "privmap/labels/label_focus.hpp"
#include "privmap/sweep/sweep_queries.hpp"

namespace privmap::batch {

namespace {

/// Labels and validity of every trajectory, in parallel (each one serial).
std::vector<TrajectoryAudit> measureAll(const EdgeLabeller& labeller, double motion_resolution,
                                        const std::vector<Trajectory>& trajectories,
                                        const AuditSettings& settings, const Progress& progress) {
  std::vector<TrajectoryAudit> audits(trajectories.size());
  progress.start("audit", trajectories.size());
  runWithThreads(settings.threads, [&] {
    tbb::parallel_for(std::size_t{0}, trajectories.size(), [&](std::size_t i) {
      progress.throwIfCancelled();
      const Trajectory& t = trajectories[i];
      TrajectoryAudit& a = audits[i];
      a.name = t.name;
      a.waypoints = t.waypoints.size();
      a.validity = checkTrajectory(labeller.checker(), t, motion_resolution);
      a.labels = labelTrajectory(labeller, t);
      progress.step();
    });
  });
  progress.finish();
  return audits;
}

RoadmapComparison compare(const TrajectoryLabels& labels, const QueryTradeOff& trade_off,
                          double epsilon) {
  RoadmapComparison c;
  const QueryHull& hull = trade_off.hull;
  c.solved = hull.solved;
  if (!c.solved) return c;
  c.hull_vertices = hull.vertices.size();
  c.front_paths = trade_off.frontSize();
  c.agnostic_length = hull.agnosticPoint().length();
  c.agnostic_violation = hull.agnosticPoint().violation();
  c.length_ratio = labels.length / c.agnostic_length;
  // Every front point (hull vertices and the rest) no longer than the trajectory, rounding
  // allowed, so that a trajectory along a roadmap path counts that path.
  const double budget = labels.length * (1.0 + 1e-9);
  for (const auto* points : {&hull.vertices, &trade_off.unsupported})
    for (const FrontPoint& p : *points)
      if (p.length() <= budget && (!c.least_violation || p.violation() < *c.least_violation))
        c.least_violation = p.violation();
  if (c.least_violation) c.excess_violation = labels.violation - *c.least_violation;
  c.fit = fitWeights(hull.vertices, labels.violation, labels.unseen, epsilon);
  return c;
}

}  // namespace

std::vector<TrajectoryAudit> auditTrajectories(const EdgeLabeller& labeller,
                                               double motion_resolution,
                                               const std::vector<Trajectory>& trajectories,
                                               const AuditSettings& settings,
                                               const Progress& progress) {
  return measureAll(labeller, motion_resolution, trajectories, settings, progress);
}

std::vector<TrajectoryAudit> auditTrajectories(const EdgeLabeller& labeller,
                                               const AuditRoadmap& roadmap,
                                               const std::vector<Trajectory>& trajectories,
                                               const AuditSettings& settings,
                                               const Progress& progress) {
  std::vector<TrajectoryAudit> audits =
      measureAll(labeller, roadmap.motion_resolution, trajectories, settings, progress);
  std::vector<std::pair<std::vector<double>, std::vector<double>>> ends;
  for (const Trajectory& t : trajectories)
    ends.emplace_back(t.waypoints.front(), t.waypoints.back());
  QueryOptions options;
  options.threads = settings.threads;
  options.blocked_vertices = {};
  const std::vector<SweepQuery> queries =
      connectQueries(roadmap.graph, labeller, roadmap.motion_resolution, ends, options);
  const EdgeMeasures edges(roadmap.graph, roadmap.labels, labeller.bundleRays());
  const std::size_t regions = labeller.kernel().regions().size();
  const TradeOffResult fronts =
      computeTradeOffs(roadmap.graph, edges, regions, queries, {/*full=*/true, settings.threads},
                       roadmap.labels.blocked, progress);
  for (std::size_t i = 0; i < audits.size(); ++i)
    audits[i].roadmap = compare(audits[i].labels, fronts.queries[i], settings.epsilon);
  // Labels of format 1 keep no sightings: no person can be seen alone.
  if (!roadmap.labels.sightings_known) return audits;
  for (std::size_t r = 0; r < regions; ++r) {
    progress.throwIfCancelled();
    LabelFocus person;
    person.regions.assign(regions, 0);
    person.regions[r] = 1;
    const EdgeLabels labels = focusLabels(roadmap.labels, regions, person);
    const std::vector<SweepQuery> focused =
        focusQueries(queries, roadmap.labels.cameras, regions, person, labeller.bundleRays());
    const EdgeMeasures measures(roadmap.graph, labels, labeller.bundleRays());
    // The hull alone: the fit needs no more.
    const TradeOffResult hulls =
        computeTradeOffs(roadmap.graph, measures, regions, focused,
                         {/*full=*/false, settings.threads}, roadmap.labels.blocked);
    for (std::size_t i = 0; i < audits.size(); ++i) {
      RoadmapComparison& c = *audits[i].roadmap;
      const QueryHull& hull = hulls.queries[i].hull;
      if (!c.solved) continue;
      const RegionExposure& seen = audits[i].labels.regions[r];
      const double length = audits[i].labels.length;
      PersonFit& p = c.people.emplace_back();
      p.seen_length = seen.focus_violation;
      p.seen_fraction = length > 0.0 ? seen.focus_violation / length : 0.0;
      // Focusing changes no connectivity: the hull is solved when the query is.
      if (hull.solved)
        p.fit =
            fitWeights(hull.vertices, seen.focus_violation, seen.focus_unseen, settings.epsilon);
    }
  }
  for (TrajectoryAudit& a : audits)
    a.roadmap->target = suspectedTarget(a.roadmap->fit, a.roadmap->people);
  return audits;
}

std::optional<std::size_t> suspectedTarget(const WeightFit& everyone,
                                           const std::vector<PersonFit>& people) {
  constexpr double kTie = 1e-9;  // the fits' relative rounding
  std::optional<std::size_t> target;
  for (std::size_t r = 0; r < people.size(); ++r) {
    const WeightFit& f = people[r].fit;
    if (f.verdict != AuditVerdict::violating || !(f.best_weight < -1.0)) continue;
    // Seeking everyone explains it as closely and as strongly: nobody in particular is sought.
    if (everyone.verdict == AuditVerdict::violating && everyone.best_gap <= f.best_gap + kTie &&
        everyone.best_weight <= f.best_weight)
      continue;
    if (!target) {
      target = r;
      continue;
    }
    // The closest fit first (an exact one beats one a few percent off), then the strongest.
    const PersonFit& t = people[*target];
    const bool closer = f.best_gap < t.fit.best_gap - kTie;
    const bool tied = !closer && f.best_gap <= t.fit.best_gap + kTie;
    const bool stronger =
        f.best_weight < t.fit.best_weight ||
        (f.best_weight == t.fit.best_weight && people[r].seen_length > t.seen_length);
    if (closer || (tied && stronger)) target = r;
  }
  return target;
}

namespace {

/// "w in [-10, -3.2] and [1, 2]", or "no weight".
std::string weights(const WeightInterval& preserving, const WeightInterval& violating) {
  if (violating.empty() && preserving.empty()) return "no weight";
  std::ostringstream s;
  s << "w in ";
  const auto side = [&](const WeightInterval& w, double sign) {
    s << "[" << general(sign * (sign > 0 ? w.from : w.to), 3) << ", "
      << general(sign * (sign > 0 ? w.to : w.from), 3) << "]";
  };
  if (!violating.empty()) side(violating, -1.0);
  if (!violating.empty() && !preserving.empty()) s << " and ";
  if (!preserving.empty()) side(preserving, 1.0);
  return s.str();
}

}  // namespace

std::string describeAudit(const TrajectoryAudit& a, const std::vector<std::string>& regions) {
  std::ostringstream s;
  const TrajectoryLabels& l = a.labels;
  s << a.name << ": " << a.waypoints << " waypoints, length " << fixed(l.length, 3)
    << ", violation fraction " << fixed(l.violationFraction(), 4);
  if (!a.validity.valid) s << ", INVALID (collides or leaves the bounds)";
  if (a.roadmap && a.roadmap->solved) {
    const RoadmapComparison& c = *a.roadmap;
    const WeightFit& f = c.fit;
    s << "; " << verdictName(f.verdict) << " (optimal for "
      << weights(f.optimal_preserving, f.optimal_violating) << ", within "
      << general(100 * f.epsilon, 3) << "% of the best for "
      << weights(f.near_preserving, f.near_violating)
      << "; best fit w = " << general(f.best_weight, 4) << ", " << fixed(100 * f.best_gap, 2)
      << "% above the best there), length x" << fixed(c.length_ratio, 3) << " the shortest";
    if (c.excess_violation)
      s << ", " << fixed(*c.excess_violation, 3)
        << " more violation than the least-violating roadmap path no longer than it";
    if (c.target) {
      const std::string who =
          *c.target < regions.size() ? regions[*c.target] : "region " + std::to_string(*c.target);
      s << "; seems to target " << who
        << " (w = " << general(c.people[*c.target].fit.best_weight, 3) << " on " << who
        << " alone)";
    }
  } else if (a.roadmap) {
    s << "; no roadmap path joins its ends";
  }
  return s.str();
}

}  // namespace privmap::batch
