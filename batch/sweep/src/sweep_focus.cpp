#include "privmap/sweep/sweep_focus.hpp"

#include <algorithm>

#include "privmap/foundation/input_error.hpp"
#include "privmap/labels/privacy_cost.hpp"

namespace privmap::batch {

std::vector<std::uint32_t> cameraIndices(const LabelInfo& info,
                                         const std::vector<std::string>& names,
                                         const std::string& field) {
  std::vector<std::uint32_t> indices;
  for (const std::string& name : names) {
    const auto it = std::find(info.cameras.begin(), info.cameras.end(), name);
    if (it == info.cameras.end()) {
      std::string known;
      for (const std::string& c : info.cameras) known += (known.empty() ? "" : ", ") + c;
      throw InputError(field + ": unknown camera '" + name + "' (the labels have: " + known + ")");
    }
    const auto index = static_cast<std::uint32_t>(it - info.cameras.begin());
    if (std::find(indices.begin(), indices.end(), index) != indices.end())
      throw InputError(field + ": camera '" + name + "' is named twice");
    indices.push_back(index);
  }
  std::sort(indices.begin(), indices.end());
  return indices;
}

FocusedSweep focusSweep(const roadmap::RoadmapGraph& graph, const LabelFile& labels,
                        const std::string& labels_label, const std::vector<SweepQuery>& queries,
                        const SweepFocus& focus, const std::string& field) {
  const auto name = [&](std::string key) {
    if (field != "--") return field + "." + key;
    std::replace(key.begin(), key.end(), '_', '-');
    return "--" + key;
  };
  requireValidPrivacyWeight(focus.others_weight, name("others_weight"));
  if (focus.targets.empty() && std::abs(focus.others_weight) != 1.0)
    throw InputError(name("others_weight") +
                     ": weighs the people who are not targets; name the targets too");
  if (!focus.whole()) requireSightings(labels, labels_label, field);
  const std::size_t regions = labels.info.regions.size();
  const std::uint64_t bundle = labels.info.bundleRays();

  FocusedSweep out;
  if (focus.whole()) {  // every plain sweep: the labels as they are, no copy
    out.queries = queries;
    out.edges = std::make_unique<EdgeMeasures>(graph, labels.labels, bundle);
    return out;
  }
  LabelFocus cameras;
  cameras.cameras =
      cameraIndices(labels.info, focus.cameras, name("cameras") + " (" + labels_label + ")");
  out.everyone = std::make_unique<LabelFile>(focusLabelFile(labels, labels_label, cameras));
  const auto chosen = static_cast<std::uint32_t>(out.everyone->info.cameras.size());
  out.queries = focusQueries(queries, labels.labels.cameras, regions, cameras, bundle);
  if (focus.targets.empty()) {
    out.edges = std::make_unique<EdgeMeasures>(graph, out.everyone->labels, bundle);
    return out;
  }

  const LabelFocus people =
      regionFocus(focus.targets, labels.info.regions, name("targets") + " (" + labels_label + ")");
  out.targets = std::make_unique<EdgeLabels>(focusLabels(out.everyone->labels, regions, people));
  const std::vector<SweepQuery> targeted =
      focusQueries(out.queries, chosen, regions, people, bundle);
  auto& edges = *(out.edges = std::make_unique<EdgeMeasures>(graph, out.everyone->labels, bundle));
  edges.others_weight = focus.others_weight;
  const bool weighs_others = std::abs(focus.others_weight) != 1.0;
  if (weighs_others) edges.others.resize(graph.edgeCount());
  for (std::size_t e = 0; e < graph.edgeCount(); ++e) {
    const double piece = graph.length(e) / static_cast<double>(out.targets->segments[e]);
    const std::uint32_t target = out.targets->violating[e];
    edges.violation[e] = piece * static_cast<double>(target);
    if (weighs_others)
      edges.others[e] = piece * static_cast<double>(out.everyone->labels.violating[e] - target);
  }
  // The connections: the targets' counts from the targeted queries, everyone's regions kept.
  for (std::size_t q = 0; q < out.queries.size(); ++q)
    for (int side = 0; side < 2; ++side) {
      QueryEnd& end = side ? out.queries[q].goal : out.queries[q].start;
      const QueryEnd& only = side ? targeted[q].goal : targeted[q].start;
      end.in_view = only.in_view;
      for (std::size_t i = 0; i < end.connections.size(); ++i) {
        QueryConnection& c = end.connections[i];
        const MotionTally& t = only.connections[i].tally;
        const double piece = t.segments ? c.measures.length / t.segments : 0.0;
        c.measures.violation = piece * static_cast<double>(t.violating);
        c.measures.others =
            weighs_others ? piece * static_cast<double>(c.tally.violating - t.violating) : 0.0;
      }
    }
  return out;
}

}  // namespace privmap::batch
