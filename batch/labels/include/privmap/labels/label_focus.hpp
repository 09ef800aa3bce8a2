#pragma once
// Labels seen through a focus: a subset of the cameras they were computed with and a subset of
// the privacy regions (docs/cameras.md). Projected from the sightings (edge_labels.hpp) alone,
// with no ray traced again: the labels of a camera subset are, bit for bit, the labels that
// labelling with those cameras alone gives; the labels of a group of people count a segment as
// violating when some chosen camera sees one of them, as a targeted double agent counts it.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "privmap/labels/edge_labels.hpp"

namespace privmap::batch {

struct LabelFocus {
  std::vector<std::uint32_t> cameras;  ///< ascending indices of the labels' cameras; empty: all
  std::vector<std::uint8_t> regions;   ///< one flag per region; empty: all

  /// Every camera and every region: the labels themselves.
  bool whole() const noexcept { return cameras.empty() && regions.empty(); }
};

/// One motion's label, as a focus projects it.
struct MotionLabelView {
  const MotionTally& tally;                  ///< segments, violating, exposed rays (per camera)
  std::span<const RegionSeen> regions;       ///< per region, ascending
  std::span<const std::uint32_t> sightings;  ///< the motion's sighting words
};

/// Reusable scratch of focusMotion (one per thread).
struct FocusScratch {
  std::vector<std::uint32_t> words, starts;
  std::vector<std::uint32_t> region_segments, touched;
};

/// The focus's label of one motion of labels with `cameras` cameras and `region_count`
/// regions: returns its tally and appends its regions and sighting words. Precondition: the
/// focus is valid for those counts (checkFocus) and the motion's sightings are known.
MotionTally focusMotion(const MotionLabelView& motion, std::uint32_t cameras,
                        std::size_t region_count, const LabelFocus& focus,
                        std::vector<RegionSeen>& regions, std::vector<std::uint32_t>& sightings,
                        FocusScratch& scratch);

/// Throws std::invalid_argument naming the problem when the focus does not fit labels with
/// `cameras` cameras and `region_count` regions (an index out of range, cameras not ascending
/// or repeated, a region mask of another size, no camera or no region chosen).
void checkFocus(const LabelFocus& focus, std::uint32_t cameras, std::size_t region_count);

/// Every edge's label through the focus (labels.cameras cameras, `region_count` regions). The
/// whole focus returns the labels unchanged; any other needs labels.sightings_known
/// (std::invalid_argument otherwise) and gives labels with the focus's camera count.
EdgeLabels focusLabels(const EdgeLabels& labels, std::size_t region_count, const LabelFocus& focus);

/// The focus on the named people (regions), by name: InputError "<field>: unknown region
/// '<name>' (the scene has: a, b, c)" for a name the list lacks, and for a repeated name.
LabelFocus regionFocus(std::span<const std::string> names, std::span<const std::string> regions,
                       const std::string& field);

}  // namespace privmap::batch
