// privmap._privmap: the library as a Python module (docs/python.md). The package privmap/
// re-exports it; each part lives in its own file (bindings.hpp).

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "errors.hpp"
#include "privmap/labels/privacy_cost.hpp"

PYBIND11_MODULE(_privmap, m) {
  m.doc() =
      "privmap's library: scenes, roadmaps, edge labels, sweeps, fronts, audits and "
      "experiments, with NumPy arrays over the library's own buffers.";
  m.attr("PAPER_WEIGHTS") = pybind11::tuple(pybind11::cast(privmap::batch::paperWeights()));
  privmap::python::bindErrors(m);
  privmap::python::bindSceneAndRoadmap(m);
  privmap::python::bindLabels(m);
  privmap::python::bindSweep(m);
  privmap::python::bindFronts(m);
  privmap::python::bindAudit(m);
  privmap::python::bindExperiment(m);
}
