#pragma once
// Two studies compared on the same queries: the paper's occlusion-free cone against privmap's
// ray bundle on one roadmap and query set (or the same replicates), per weight the paired
// difference (second − first) of each query's violation fraction and length, with its
// interval (two-level over roadmaps with replicates) and the Wilcoxon signed-rank test; and
// how the report prints it.

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "privmap/stats/bootstrap.hpp"
#include "privmap/sweep/run_table.hpp"

namespace privmap::batch {

/// {"first", "second", "what", "weights": [{"weight", "violation_fraction": paired,
/// "length": paired}]} with paired = {"pairs", "mean_difference", "ci95", "wilcoxon"}. The two
/// tables must have the same weights and rows (the same queries); throws std::invalid_argument
/// otherwise.
nlohmann::json compareStudies(const std::string& first, const RunTable& a,
                              const std::string& second, const RunTable& b, const std::string& what,
                              const stats::BootstrapSettings& settings);

/// The report's section of the comparisons (nothing when there are none).
void comparisonSection(std::ostream& md, const nlohmann::json& comparisons);

}  // namespace privmap::batch
