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
};

/// One claim of the paper checked on one study.
struct ClaimCheck {
  bool applies = false;  ///< the study has the weights (and regions) the claim is about
  bool holds = false;
  std::string value;  ///< the numbers behind the verdict, e.g. "max 0.0012"
};

struct Claim {
  std::string text;                ///< as the paper states it
  std::vector<ClaimCheck> checks;  ///< per study, in study order
};

/// The paper's claims, checked on each study (crowd studies are left out):
///  1. privacy-preserving weights (w > 1) keep the mean violation fraction below 0.25%, over all
///     queries and over those whose start and goal are out of view;
///  2. at w = −2 the mean violation fraction exceeds 0.58;
///  3. at w = −2 paths stay under 1.4 × the agnostic length (mean paired ratio);
///  4. on the violating side, mean violation fraction and mean length grow with |w|;
///  5. with 3 privacy regions, agnostic paths violate about a quarter of the time (mean
///     violation fraction at |w| = 1 within 0.20–0.30).
std::vector<Claim> checkPaperClaims(const std::vector<StudyOutcome>& studies);

struct RunFacts {
  std::string experiment, experiment_hash, git_revision, machine, created;
  double wall_seconds = 0.0;
  std::vector<std::pair<std::string, double>> stage_seconds;  ///< stage name, seconds
  std::string overview_figure;                                ///< relative path, empty when none
  std::string fronts_overview_figure;                         ///< relative path, empty when none
};

std::string runReport(const RunFacts& facts, const std::vector<StudyOutcome>& studies);

}  // namespace privmap::batch
