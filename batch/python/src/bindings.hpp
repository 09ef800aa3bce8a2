#pragma once
// The parts of the privmap module, one file each: what each binds is documented in the
// Python docstrings and in privmap/*.pyi.

#include <pybind11/pybind11.h>

#include <string_view>

namespace privmap::python {

void bindSceneAndRoadmap(pybind11::module_& m);  ///< Scene, Roadmap, build_roadmap
void bindLabels(pybind11::module_& m);           ///< Labels, label
void bindSweep(pybind11::module_& m);            ///< draw_queries, sweep, Sweep
void bindFronts(pybind11::module_& m);           ///< fronts, Fronts
void bindAudit(pybind11::module_& m);            ///< audit
void bindExperiment(pybind11::module_& m);       ///< run_experiment

/// How a size limit is lifted from Python, for require().
inline constexpr std::string_view kPythonLiftHint = "pass allow_large=True to run it anyway";

}  // namespace privmap::python
