#pragma once
// What a sweep counts as seen (docs/cameras.md): some of its labels' cameras, and for a
// targeted double agent some of the people. Everything comes from the cached labels and the
// queries' connection labels through label_focus.hpp; no ray is traced again.
//
// An untargeted sweep through a camera subset sees what those cameras see of anyone. A
// targeted sweep costs the targets' seen length V by the sweep's weight and the rest of each
// edge by `others_weight` on the length O that sees someone else but no target
// (privacy_cost.hpp targetedCost); its records' `violation` is then the targets' seen length.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "privmap/labels/label_file.hpp"
#include "privmap/sweep/sweep.hpp"
#include "privmap/sweep/sweep_queries.hpp"

namespace privmap::batch {

/// By name, as experiment files and the command line give them.
struct SweepFocus {
  std::vector<std::string> cameras;  ///< a subset of the labels' cameras; empty: all of them
  std::vector<std::string> targets;  ///< regions the weight seeks or avoids; empty: everyone
  double others_weight = 1.0;        ///< how seeing the others costs (1: ignored)

  bool whole() const noexcept {
    return cameras.empty() && targets.empty() && std::abs(others_weight) == 1.0;
  }
};

/// The labels and queries a focused sweep searches, with its edge measures (which point into
/// the labels: both live on the heap, so the whole moves freely). A whole focus copies no
/// labels: `everyone` stays null and the measures point at the caller's labels, which must
/// then outlive it.
struct FocusedSweep {
  std::unique_ptr<LabelFile> everyone;  ///< the chosen cameras' labels of every region
  std::unique_ptr<EdgeLabels> targets;  ///< the chosen cameras' labels of the targets, or null
  std::vector<SweepQuery> queries;
  std::unique_ptr<EdgeMeasures> edges;
};

/// Throws InputError naming the field and the labels for an unknown camera or region name, a
/// repeat, an invalid others weight, an others weight without targets, or labels of format 1
/// (which keep no sightings) when the focus is not whole. `field` prefixes the fields:
/// "focus" names them focus.cameras, focus.targets and focus.others_weight; "--" names them
/// as the command line spells them (--cameras, --targets, --others-weight).
FocusedSweep focusSweep(const roadmap::RoadmapGraph& graph, const LabelFile& labels,
                        const std::string& labels_label, const std::vector<SweepQuery>& queries,
                        const SweepFocus& focus, const std::string& field);

/// The focus's camera indices into the labels' cameras (ascending), or InputError.
std::vector<std::uint32_t> cameraIndices(const LabelInfo& info,
                                         const std::vector<std::string>& names,
                                         const std::string& field);

}  // namespace privmap::batch
