// draw_queries, sweep() and privmap.Sweep.

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <limits>

#include "bindings.hpp"
#include "handles.hpp"
#include "interruptible_call.hpp"
#include "json_objects.hpp"
#include "privmap/labels/privacy_cost.hpp"
#include "privmap/sweep/sweep_outputs.hpp"
#include "query_table.hpp"
#include "stage_settings.hpp"

namespace py = pybind11;

namespace privmap::python {

namespace {

/// A sweep's answers with the inputs they refer to.
struct SweepHandle {
  batch::SweepRun run;
  std::shared_ptr<const roadmap::Roadmap> roadmap;
  LabelsHandle labels;
};

/// runs.csv as columns (unsolved rows: NaN), for pandas.DataFrame.
py::dict runColumns(const SweepHandle& s) {
  const batch::SweepResult& result = s.run.result;
  const std::vector<std::string>& regions = s.labels.file->info.regions;
  const bool exposure = s.labels.hasExposure();
  const std::size_t rows = result.queries * result.weights.size();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  py::array_t<std::int64_t> query(rows), ends(rows);
  py::array_t<double> weight(rows), fraction(rows), length(rows), violation(rows),
      exposure_col(rows), ratio(rows), vertices(rows), cost(rows);
  py::array_t<bool> solved(rows);
  py::array_t<double> seen({rows, regions.size()});
  auto sn = seen.mutable_unchecked<2>();
  std::size_t row = 0;
  for (std::size_t q = 0; q < result.queries; ++q) {
    for (std::size_t w = 0; w < result.weights.size(); ++w, ++row) {
      const batch::PathRecord& r = result.at(q, w);
      const auto value = [&](double v) { return r.solved ? v : nan; };
      query.mutable_at(row) = static_cast<std::int64_t>(q);
      weight.mutable_at(row) = result.weights[w];
      solved.mutable_at(row) = r.solved;
      fraction.mutable_at(row) = value(r.violationFraction());
      length.mutable_at(row) = value(r.length);
      violation.mutable_at(row) = value(r.violation);
      exposure_col.mutable_at(row) = exposure ? value(r.exposure) : nan;
      ratio.mutable_at(row) = result.lengthRatio(q, w);
      vertices.mutable_at(row) = value(static_cast<double>(r.vertices.size()));
      cost.mutable_at(row) = value(r.cost);
      ends.mutable_at(row) = result.ends_in_view[q];
      for (std::size_t i = 0; i < regions.size(); ++i) sn(row, i) = value(r.seen[i]);
    }
  }
  py::dict columns;
  columns["query"] = query;
  columns["weight"] = weight;
  columns["solved"] = solved;
  columns["violation_fraction"] = fraction;
  columns["length"] = length;
  columns["violation"] = violation;
  columns["exposure"] = exposure_col;
  columns["length_ratio"] = ratio;
  columns["path_vertices"] = vertices;
  columns["cost"] = cost;
  columns["ends_in_view"] = ends;
  py::object by_region = seen.attr("T");
  for (std::size_t i = 0; i < regions.size(); ++i)
    columns[py::str("seen:" + regions[i])] = by_region[py::int_(i)];
  return columns;
}

/// The configurations of the path a query took at a weight (start, vertices, goal), or None.
py::object pathOf(const SweepHandle& s, std::size_t query, double weight) {
  const batch::SweepResult& result = s.run.result;
  if (query >= result.queries)
    throw py::index_error("query " + std::to_string(query) + " of " +
                          std::to_string(result.queries));
  const auto w = std::find(result.weights.begin(), result.weights.end(), weight);
  if (w == result.weights.end()) throw py::key_error("weight not in the sweep's weights");
  const batch::PathRecord& r =
      result.at(query, static_cast<std::size_t>(w - result.weights.begin()));
  if (!r.solved) return py::none();
  const nlohmann::json configurations =
      batch::pathConfigurations(r, s.roadmap->graph, s.run.queries[query]);
  return py::module_::import("numpy").attr("array")(toPython(configurations));
}

}  // namespace

void bindSweep(py::module_& m) {
  py::class_<SweepHandle, std::shared_ptr<SweepHandle>>(
      m, "Sweep", "The answers of a weight sweep: every query at every weight, paired.")
      .def_property_readonly("weights", [](const SweepHandle& s) { return s.run.result.weights; })
      .def_property_readonly("query_count",
                             [](const SweepHandle& s) { return s.run.result.queries; })
      .def_property_readonly(
          "solved", [](const SweepHandle& s) { return s.run.solved; },
          "(query, weight) pairs with a path.")
      .def_property_readonly(
          "unattached", [](const SweepHandle& s) { return s.run.unattached; },
          "Queries with an end that could not join the roadmap.")
      .def_property_readonly("query_seconds",
                             [](const SweepHandle& s) { return s.run.query_seconds; })
      .def_property_readonly("search_seconds",
                             [](const SweepHandle& s) { return s.run.result.seconds; })
      .def_property_readonly(
          "queries",
          [](const SweepHandle& s) {
            return queryTable(s.run.queries, s.roadmap->graph.dimension());
          },
          "The queries' ends (as draw_queries returns them).")
      .def_property_readonly("runs", &runColumns,
                             "runs.csv as columns (NaN where unsolved): pandas.DataFrame(s.runs).")
      .def_property_readonly(
          "summary",
          [](const SweepHandle& s) {
            return toPython(batch::sweepSummary(s.run.result, s.labels.file->info.regions,
                                                s.labels.hasExposure()));
          },
          "summary.json as a dict: per weight, distributions of violation fraction and length.")
      .def(
          "runs_csv",
          [](const SweepHandle& s) {
            return batch::runsCsv(s.run.result, s.labels.file->info.regions,
                                  s.labels.hasExposure());
          },
          "runs.csv's text, from the writer `privmap sweep` uses (the same bytes).")
      .def("path", &pathOf, py::arg("query"), py::arg("weight"),
           "The configurations along the path of `query` at `weight` (start, roadmap vertices, "
           "goal) as a k x d array; None when unsolved.")
      .def("__repr__", [](const SweepHandle& s) {
        return "<privmap.Sweep " + batch::describeSweep(s.run) + ">";
      });

  m.def(
      "draw_queries",
      [](const SceneHandle& scene, const RoadmapHandle& roadmap, const LabelsHandle& labels,
         double queries, std::uint64_t seed, bool query_vertices, std::size_t threads,
         bool allow_large, const py::object& progress) {
        const batch::SweepSettings settings = sweepSettings(batch::paperWeights(), queries, seed,
                                                            query_vertices, threads, allow_large);
        const batch::StageQueries drawn = callInterruptibly(
            [&](const Progress& p) {
              return batch::drawStageQueries(*scene.scene, *roadmap.roadmap, *labels.file, settings,
                                             p, inputNames(scene, roadmap, labels));
            },
            progress);
        return queryTable(drawn.queries, roadmap.roadmap->graph.dimension());
      },
      py::arg("scene"), py::arg("roadmap"), py::arg("labels"), py::kw_only(),
      py::arg("queries") = 100, py::arg("seed") = 1, py::arg("query_vertices") = false,
      py::arg("threads") = 0, py::arg("allow_large") = false, py::arg("progress") = py::none(),
      "Draws a sweep's queries (the same ones sweep() and fronts() answer for this seed): "
      "{'start', 'goal': Q x d arrays, 'start_in_view', 'goal_in_view', 'attached'}.");

  m.def(
      "sweep",
      [](const SceneHandle& scene, const RoadmapHandle& roadmap, const LabelsHandle& labels,
         std::vector<double> weights, double queries, std::uint64_t seed, bool query_vertices,
         std::vector<std::string> cameras, std::vector<std::string> targets, double others_weight,
         std::size_t threads, bool allow_large, const py::object& progress) {
        batch::SweepSettings settings =
            sweepSettings(std::move(weights), queries, seed, query_vertices, threads, allow_large);
        settings.focus = {std::move(cameras), std::move(targets), others_weight};
        auto run = callInterruptibly(
            [&](const Progress& p) {
              return batch::runSweepStage(*scene.scene, *roadmap.roadmap, *labels.file, settings, p,
                                          inputNames(scene, roadmap, labels));
            },
            progress);
        return std::make_shared<SweepHandle>(SweepHandle{std::move(run), roadmap.roadmap, labels});
      },
      py::arg("scene"), py::arg("roadmap"), py::arg("labels"), py::kw_only(),
      py::arg("weights") = batch::paperWeights(), py::arg("queries") = 100, py::arg("seed") = 1,
      py::arg("query_vertices") = false, py::arg("cameras") = std::vector<std::string>{},
      py::arg("targets") = std::vector<std::string>{}, py::arg("others_weight") = 1.0,
      py::arg("threads") = 0, py::arg("allow_large") = false, py::arg("progress") = py::none(),
      "Answers random queries for every weight on the cached labels, as `privmap sweep` does "
      "(the same settings give the same runs.csv). Weights |w| >= 1. cameras: the labels' "
      "cameras the weights see (default all); targets: the people they seek or protect "
      "(default everyone), others_weight: how seeing the others costs (docs/cameras.md). "
      "Releases the GIL; Ctrl-C stops it (KeyboardInterrupt).");
}

}  // namespace privmap::python
