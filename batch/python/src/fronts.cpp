// fronts() and privmap.Fronts: every weight at once (docs/fronts.md).

#include <pybind11/stl.h>

#include <optional>

#include "bindings.hpp"
#include "handles.hpp"
#include "interruptible_call.hpp"
#include "json_objects.hpp"
#include "privmap/foundation/input_error.hpp"
#include "privmap/fronts/front_outputs.hpp"
#include "privmap/fronts/front_stage.hpp"
#include "privmap/fronts/length_budgets.hpp"
#include "privmap/labels/privacy_cost.hpp"
#include "query_table.hpp"
#include "stage_settings.hpp"

namespace py = pybind11;

namespace privmap::python {

namespace {

struct FrontsHandle {
  batch::FrontRun run;
  std::vector<double> budgets;  ///< answered (with the full front), else empty
  std::shared_ptr<const roadmap::Roadmap> roadmap;
  LabelsHandle labels;
};

std::shared_ptr<FrontsHandle> fronts(const SceneHandle& scene, const RoadmapHandle& roadmap,
                                     const LabelsHandle& labels, std::vector<double> weights,
                                     double queries, std::uint64_t seed, bool query_vertices,
                                     bool full, std::optional<std::vector<double>> budgets,
                                     std::size_t threads, bool allow_large,
                                     const py::object& progress) {
  batch::FrontSettings settings;
  static_cast<batch::SweepSettings&>(settings) =
      sweepSettings(std::move(weights), queries, seed, query_vertices, threads, allow_large);
  settings.full = full;
  if (budgets) {
    if (!full) throw InputError("budgets: budgets are answered on the full front; add full=True");
    settings.budgets = *budgets;
  }
  batch::requireValidFrontSettings(settings, kPythonLiftHint);
  auto run = callInterruptibly(
      [&](const Progress& p) {
        return batch::runFrontStage(*scene.scene, *roadmap.roadmap, *labels.file, settings, p,
                                    inputNames(scene, roadmap, labels));
      },
      progress);
  return std::make_shared<FrontsHandle>(FrontsHandle{
      std::move(run), full ? settings.budgets : std::vector<double>{}, roadmap.roadmap, labels});
}

}  // namespace

void bindFronts(py::module_& m) {
  py::class_<FrontsHandle, std::shared_ptr<FrontsHandle>>(
      m, "Fronts",
      "Each query's trade-off between violation V and unseen length U: the hull (the paths "
      "optimal for some weight, each with its weight intervals) and, with full=True, the whole "
      "Pareto front and length budgets.")
      .def_property_readonly("query_count",
                             [](const FrontsHandle& f) { return f.run.result.queries.size(); })
      .def_property_readonly("solved", [](const FrontsHandle& f) { return f.run.solved; })
      .def_property_readonly("full", [](const FrontsHandle& f) { return f.run.result.full; })
      .def_property_readonly("budgets", [](const FrontsHandle& f) { return f.budgets; })
      .def_property_readonly(
          "queries",
          [](const FrontsHandle& f) {
            return queryTable(f.run.queries, f.roadmap->graph.dimension());
          },
          "The queries' ends (as draw_queries returns them).")
      .def_property_readonly(
          "summary",
          [](const FrontsHandle& f) {
            return toPython(batch::frontSummary(f.run.result, f.run.at_weights, f.budgets,
                                                f.labels.file->info.regions,
                                                f.labels.hasExposure()));
          },
          "summary.json of `privmap front` as a dict.")
      .def(
          "fronts_csv",
          [](const FrontsHandle& f) {
            return batch::frontsCsv(f.run.result, f.labels.hasExposure());
          },
          "fronts.csv's text (one row per front point), from the writer `privmap front` uses.")
      .def(
          "budgets_csv",
          [](const FrontsHandle& f) -> py::object {
            if (!f.run.result.full) return py::none();
            return py::str(batch::budgetsCsv(f.run.result, f.budgets));
          },
          "budgets.csv's text (with full=True), else None.")
      .def("__repr__", [](const FrontsHandle& f) {
        return "<privmap.Fronts " + batch::describeFronts(f.run) + ">";
      });

  m.def("fronts", &fronts, py::arg("scene"), py::arg("roadmap"), py::arg("labels"), py::kw_only(),
        py::arg("weights") = batch::paperWeights(), py::arg("queries") = 100, py::arg("seed") = 1,
        py::arg("query_vertices") = false, py::arg("full") = false, py::arg("budgets") = py::none(),
        py::arg("threads") = 0, py::arg("allow_large") = false, py::arg("progress") = py::none(),
        "Every weight at once for the sweep's queries, as `privmap front` does; `weights` are "
        "summarised by lookup on the hulls, `budgets` (x the agnostic length, > 1) need "
        "full=True. Releases the GIL; Ctrl-C stops it (KeyboardInterrupt).");
}

}  // namespace privmap::python
