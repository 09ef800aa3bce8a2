#include "run_comparisons.hpp"

#include "privmap/experiment/study_comparison.hpp"
#include "privmap/labels/label_settings.hpp"
#include "run_state.hpp"

namespace privmap::batch::run {

namespace {

/// The studies draw the same queries on the same roadmaps, so their rows pair up.
bool sameQueries(const Study& a, const Study& b) {
  return a.scene == b.scene && a.group == b.group && a.roadmap.vertices == b.roadmap.vertices &&
         a.roadmap.seed == b.roadmap.seed && a.weights == b.weights && a.queries == b.queries &&
         a.seed == b.seed && a.replicates.roadmaps == b.replicates.roadmaps &&
         a.replicates.queries == b.replicates.queries;
}

std::string labelsText(const Study& s) { return describeVisibility(s.labels.visibility); }

}  // namespace

nlohmann::json compareRunStudies(const RunState& st) {
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t i = 0; i < st.sweeps.size(); ++i)
    for (std::size_t j = i + 1; j < st.sweeps.size(); ++j) {
      const Study &a = *st.sweeps[i].study, &b = *st.sweeps[j].study;
      if (!sameQueries(a, b) || labelsText(a) == labelsText(b)) continue;
      const std::vector<std::string>& regions = st.sweeps[i].labels->labels->info.regions;
      const RunTable ta = readReplicateRuns(studyRuns(st, a), a.weights, regions);
      const RunTable tb = readReplicateRuns(studyRuns(st, b), b.weights, regions);
      out.push_back(
          compareStudies(a.name, ta, b.name, tb,
                         labelsText(b) + " against " + labelsText(a) + " on the same queries",
                         st.experiment.intervals));
    }
  return out;
}

}  // namespace privmap::batch::run
