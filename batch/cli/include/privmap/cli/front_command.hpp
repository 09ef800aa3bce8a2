#pragma once
// `privmap front`: every privacy weight at once. Loads a scene, its roadmap and the roadmap's
// labels, runs the front stage (runFrontStage) and writes the front folder whole
// (writeFrontFolder), then prints a summary line and, with the full front, a row per budget.
//
// `privmap sweep --from-front DIR`: a sweep folder answered from a front folder's hulls, no
// search: the same queries (the front's), any weights.

#include <filesystem>
#include <ostream>

#include "privmap/experiment/front_folder.hpp"
#include "privmap/experiment/sweep_folder.hpp"

namespace privmap::batch {

/// Runs the fronts and writes the folder (InputError for mismatched inputs, bad settings or an
/// output folder holding other results).
FrontRun frontCommand(const FrontOptions& options, std::ostream& out);

/// Which query settings the sweep's command line gave: with --from-front they come from the
/// front folder, and one given must agree with it.
struct GivenQuerySettings {
  bool queries = false, seed = false, query_vertices = false;
};

/// Writes the sweep folder `options.output` for `options.weights` from the hulls in
/// `front_folder` (InputError when its roadmap or labels are not the given ones, or a given
/// query setting differs from the front's). Returns the number of (query, weight) answers at
/// a hull breakpoint, where the lookup breaks the tie.
std::size_t sweepFromFrontCommand(SweepOptions options, const std::filesystem::path& front_folder,
                                  const GivenQuerySettings& given, std::ostream& out);

}  // namespace privmap::batch
