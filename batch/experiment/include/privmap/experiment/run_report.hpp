#pragma once
// report.md of `privmap run`: a table per study, its figure, and the paper's claims (section V)
// each checked against the numbers, holding or not, with the occlusion-aware studies beside the
// paper's occlusion-free cone.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace privmap::batch {

/// What the report needs of one finished study.
struct StudyOutcome {
  std::string name, title;
  std::string scene, group;     ///< scene file stem, planning group
  std::string model;            ///< "analytic" or "rays 1024, occlusion on"
  std::size_t regions = 0;      ///< privacy regions in the scene
  nlohmann::json summary;       ///< the sweep's summary.json
  std::string sweep_folder;     ///< relative to the report
  std::string figure;           ///< relative to the report; empty when no figure was drawn
  bool crowd = false;           ///< a crowd study: `summary` is its summary.json (crowd format)
  nlohmann::json fronts;        ///< its fronts' summary.json; null without fronts
  std::string fronts_folder;    ///< relative to the report
  std::string fronts_figure;    ///< relative to the report; empty when none was drawn
  nlohmann::json planners;      ///< its planner study's summary.json; null without one
  std::string planners_folder;  ///< relative to the report
  std::string planners_figure;  ///< relative to the report; empty when none was drawn
  nlohmann::json sensors;       ///< its cameras-and-targets summary.json; null without one
  std::string sensors_folder;   ///< relative to the report
  std::string sensors_figure;   ///< relative to the report; empty when none was drawn
};

/// A claim's verdict on one study, judged on the 95% interval of the measure, not its mean
/// alone: the whole interval on the claim's side of the paper's threshold holds, the whole
/// interval on the other side does not hold, an interval straddling the threshold is
/// inconclusive (more replicates may decide it).
enum class Verdict { Holds, DoesNotHold, Inconclusive };

/// "✅ holds", "❌ does not hold", "❔ inconclusive".
std::string verdictText(Verdict v);

/// One claim of the paper checked on one study.
struct ClaimCheck {
  bool applies = false;  ///< the study has the weights (and regions) the claim is about
  Verdict verdict = Verdict::Inconclusive;
  std::string value;  ///< the numbers behind the verdict with their intervals,
                      ///< e.g. "mean 0.537 [0.512, 0.561]"
};

struct Claim {
  std::string text;                ///< as the paper states it
  std::vector<ClaimCheck> checks;  ///< per study, in study order
};

/// The paper's claims, checked on each study (crowd studies are left out), each on the
/// intervals of summary.json (privmap/sweep/run_table.hpp):
///  1. privacy-preserving weights (w > 1) keep the mean violation fraction below 0.25%, over all
///     queries and over those whose start and goal are out of view (every preserving weight's
///     interval below 0.25% holds; one entirely above does not);
///  2. at w = −2 the mean violation fraction exceeds 0.58;
///  3. at w = −2 paths stay under 1.4 × the agnostic length (mean paired ratio);
///  4. on the violating side, mean violation fraction and mean length grow with |w| (the paired
///     difference of each step −2 → −5 → −10 on the same queries: every interval above 0
///     holds, one below 0 does not);
///  5. with 3 privacy regions, agnostic paths violate about a quarter of the time (mean
///     violation fraction at |w| = 1 within 0.20–0.30).
std::vector<Claim> checkPaperClaims(const std::vector<StudyOutcome>& studies);

struct RunFacts {
  std::string experiment, experiment_hash, git_revision, machine, created;
  double wall_seconds = 0.0;
  std::vector<std::pair<std::string, double>> stage_seconds;  ///< stage name, seconds
  std::string overview_figure;                                ///< relative path, empty when none
  std::string fronts_overview_figure;                         ///< relative path, empty when none
  /// Paired comparisons between studies on the same queries (run_comparisons.hpp); may be empty.
  nlohmann::json comparisons = nlohmann::json::array();
};

std::string runReport(const RunFacts& facts, const std::vector<StudyOutcome>& studies);

}  // namespace privmap::batch
