#pragma once
// `privmap inspect visibility`: which privacy regions the camera sees, per configuration row.
//
// One JSON line per row of the configuration file:
//   {"row": i, "config": [...], "camera": {"link", "xyz", "quat_wxyz", "axis"},
//    "model": "rays"|"analytic", "occlusion": bool, "rays": N,
//    "seen": [region indices], "exposure": fraction of the bundle's rays that see some region,
//    "rays_seen": [rays that see region j, for every region j], "rays_traced": Embree rays}
// The analytic model has no rays: its "exposure" and "rays_seen" are null. The whole output is
// built before any of it is written, so bad input (InputError) prints nothing.

#include <filesystem>
#include <ostream>
#include <string>

#include "privmap/kernels/visibility.hpp"

namespace privmap::batch {

void inspectVisibility(const std::filesystem::path& scene, const std::string& group,
                       const std::filesystem::path& configs,
                       const kernels::VisibilitySettings& settings, std::ostream& out);

}  // namespace privmap::batch
