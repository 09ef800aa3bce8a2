// privmap.Labels and label().

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <optional>

#include "arrays.hpp"
#include "bindings.hpp"
#include "handles.hpp"
#include "interruptible_call.hpp"
#include "privmap/labels/label_settings.hpp"
#include "privmap/labels/label_stage.hpp"

namespace py = pybind11;

namespace privmap::python {

using namespace privmap::batch;  // this file binds the labels layer

LabelsHandle::LabelsHandle(std::shared_ptr<const LabelFile> labels, const RoadmapHandle& of,
                           std::string name)
    : file(std::move(labels)),
      roadmap(of.roadmap),
      measures(std::make_shared<const EdgeMeasures>(roadmap->graph, file->labels,
                                                    file->info.bundleRays())),
      label(std::move(name)) {}

namespace {

LabelsHandle label(const SceneHandle& scene, const RoadmapHandle& roadmap, const std::string& model,
                   bool occlusion, double rays, std::optional<double> resolution,
                   std::vector<std::string> cameras, std::size_t threads, bool allow_large,
                   const py::object& progress) {
  LabelSettings settings;
  settings.cameras = std::move(cameras);
  settings.visibility = visibilitySettings(model, occlusion ? "on" : "off", rays, allow_large);
  if (resolution) require(checkResolution(*resolution), "resolution", {});
  require(checkSegmentCount(roadmap.roadmap->graph,
                            resolution.value_or(roadmap.roadmap->info.resolution), allow_large),
          "resolution", kPythonLiftHint);
  settings.resolution = resolution;
  settings.threads = threads;
  settings.allow_large = allow_large;
  LabelResult result = callInterruptibly(
      [&](const Progress& p) {
        return computeLabels(*scene.scene, *roadmap.roadmap, settings, p, scene.label,
                             roadmap.label);
      },
      progress);
  // Sealed as saveLabels writes them, so the checksum is the one the file will have.
  auto file = std::make_shared<const LabelFile>(
      parseLabels(serializeLabels(result.info, result.labels), "labels"));
  return LabelsHandle(std::move(file), roadmap, "labels");
}

/// Seen length of every region along every edge: E x R (computed from the sparse counts).
py::array_t<double> seenLengths(const LabelsHandle& l) {
  const EdgeLabels& labels = l.file->labels;
  const std::size_t regions = l.file->info.regions.size();
  py::array_t<double> seen({labels.edgeCount(), regions});
  auto out = seen.mutable_unchecked<2>();
  for (std::size_t e = 0; e < labels.edgeCount(); ++e) {
    for (std::size_t r = 0; r < regions; ++r) out(e, r) = 0.0;
    for (const RegionSeen& s : labels.regionsSeen(e))
      out(e, s.region) = seenLength(l.measures->length[e], labels.segments[e], s);
  }
  return seen;
}

/// One column per edge attribute, as pandas.DataFrame takes it.
py::dict edgeTable(py::object self) {
  const LabelsHandle& l = self.cast<const LabelsHandle&>();
  const auto& g = l.roadmap->graph;
  py::array_t<std::uint32_t> source(g.edgeCount()), target(g.edgeCount());
  auto s = source.mutable_unchecked<1>();
  auto t = target.mutable_unchecked<1>();
  for (std::size_t e = 0; e < g.edgeCount(); ++e) {
    s(e) = g.source(e);
    t(e) = g.target(e);
  }
  py::dict table;
  table["source"] = source;
  table["target"] = target;
  table["length"] = self.attr("length");
  table["violation"] = self.attr("violation");
  table["exposure"] = self.attr("exposure");
  table["segments"] = self.attr("segments");
  table["blocked"] = self.attr("blocked");
  const py::array_t<double> seen = seenLengths(l);
  py::object columns = seen.attr("T");
  for (std::size_t r = 0; r < l.file->info.regions.size(); ++r)
    table[py::str("seen:" + l.file->info.regions[r])] = columns[py::int_(r)];
  return table;
}

}  // namespace

void bindLabels(py::module_& m) {
  py::class_<LabelsHandle, std::shared_ptr<LabelsHandle>>(
      m, "Labels",
      "What the camera sees along each roadmap edge (canonical edge order). Count arrays are "
      "read-only views of the label file's arrays and length, violation and exposure views of "
      "the lengths computed once from them (no copy): .base is this object.")
      .def_static(
          "load",
          [](const std::filesystem::path& file, const RoadmapHandle& roadmap) {
            py::gil_scoped_release release;
            auto labels = std::make_shared<const LabelFile>(loadLabels(file));
            requireLabelsForRoadmap(*labels, file.string(), *roadmap.roadmap, roadmap.label);
            return LabelsHandle(std::move(labels), roadmap, file.string());
          },
          py::arg("file"), py::arg("roadmap"),
          "Reads and checks a label file and that it labels `roadmap` (InputError naming both "
          "files otherwise).")
      .def(
          "save",
          [](const LabelsHandle& l, const std::filesystem::path& file) {
            py::gil_scoped_release release;
            return saveLabels(file, l.file->info, l.file->labels);
          },
          py::arg("file"), "Writes the label file atomically; returns its size in bytes.")
      .def_property_readonly(
          "model",
          [](const LabelsHandle& l) {
            return std::string(visibilityModelName(l.file->info.visibility.model));
          })
      .def_property_readonly(
          "occlusion", [](const LabelsHandle& l) { return l.file->info.visibility.occlusion; })
      .def_property_readonly("rays",
                             [](const LabelsHandle& l) -> py::object {
                               if (!l.hasExposure()) return py::none();
                               return py::int_(l.file->info.visibility.rays);
                             })
      .def_property_readonly("resolution",
                             [](const LabelsHandle& l) { return l.file->info.resolution; })
      .def_property_readonly("regions", [](const LabelsHandle& l) { return l.file->info.regions; })
      .def_property_readonly("checksum",
                             [](const LabelsHandle& l) { return l.file->checksum.hex(); })
      .def_property_readonly("roadmap_checksum",
                             [](const LabelsHandle& l) { return l.roadmap->checksum.hex(); })
      .def_property_readonly(
          "segments",
          [](py::object self) {
            return view<std::uint32_t>(self.cast<const LabelsHandle&>().file->labels.segments,
                                       self);
          },
          "n per edge: the segments whose midpoints were labelled (uint32 view).")
      .def_property_readonly(
          "violating",
          [](py::object self) {
            return view<std::uint32_t>(self.cast<const LabelsHandle&>().file->labels.violating,
                                       self);
          },
          "k per edge: segments whose midpoint sees some region (uint32 view).")
      .def_property_readonly(
          "exposed_rays",
          [](py::object self) {
            return view<std::uint64_t>(self.cast<const LabelsHandle&>().file->labels.exposed_rays,
                                       self);
          },
          "Per edge, bundle rays that saw some region, summed over segments (uint64 view).")
      .def_property_readonly(
          "region_offsets",
          [](py::object self) {
            return view<std::uint64_t>(self.cast<const LabelsHandle&>().file->labels.region_offsets,
                                       self);
          },
          "CSR offsets (E + 1) into region_seen.")
      .def_property_readonly(
          "region_seen",
          [](py::object self) {
            const auto& seen = self.cast<const LabelsHandle&>().file->labels.region_seen;
            static_assert(sizeof(RegionSeen) == 2 * sizeof(std::uint32_t));
            return view(std::span<const std::uint32_t>(
                            reinterpret_cast<const std::uint32_t*>(seen.data()), 2 * seen.size()),
                        2, self);
          },
          "K x 2 uint32 view: (region, segments seeing it) for edge e's rows "
          "region_offsets[e]:region_offsets[e+1].")
      .def_property_readonly(
          "blocked",
          [](py::object self) -> py::object {
            const auto& l = self.cast<const LabelsHandle&>();
            const auto& blocked = l.file->labels.blocked;
            if (blocked.empty())
              return py::module_::import("numpy").attr("zeros")(l.file->labels.edgeCount(), "bool");
            return view<std::uint8_t>(blocked, self).attr("astype")("bool");
          },
          "Per edge: no path may take it (a crowd instance's labels); all False otherwise.")
      .def_property_readonly(
          "length",
          [](py::object self) {
            return view<double>(self.cast<const LabelsHandle&>().measures->length, self);
          },
          "L per edge (float64 view).")
      .def_property_readonly(
          "violation",
          [](py::object self) {
            return view<double>(self.cast<const LabelsHandle&>().measures->violation, self);
          },
          "V per edge: the violating length k L / n (float64 view).")
      .def_property_readonly(
          "exposure",
          [](py::object self) -> py::object {
            const auto& l = self.cast<const LabelsHandle&>();
            if (!l.hasExposure()) return py::none();
            return view<double>(l.measures->exposure, self);
          },
          "The exposure integral per edge (float64 view); None for the analytic model.")
      .def_property_readonly("seen", &seenLengths,
                             "E x R float64 (computed): seen length of region r along edge e.")
      .def("table", &edgeTable,
           "One column per edge attribute (source, target, length, violation, exposure, "
           "segments, blocked, seen:<region>...), for pandas.DataFrame.")
      .def_property_readonly(
          "cameras", [](const LabelsHandle& l) { return l.file->info.cameras; },
          "The cameras the labels look through, in label order ('camera': the group's own).")
      .def("__repr__", [](const LabelsHandle& l) {
        return "<privmap.Labels " + std::to_string(l.file->labels.edgeCount()) + " edges, " +
               describeVisibility(l.file->info.visibility) + ">";
      });

  m.def("label", &label, py::arg("scene"), py::arg("roadmap"), py::kw_only(),
        py::arg("model") = "rays", py::arg("occlusion") = true,
        py::arg("rays") = static_cast<double>(kernels::kDefaultRayCount),
        py::arg("resolution") = py::none(), py::arg("cameras") = std::vector<std::string>{},
        py::arg("threads") = 0, py::arg("allow_large") = false, py::arg("progress") = py::none(),
        "Labels every edge of `roadmap` (built in `scene`) as `privmap label` does: the same "
        "settings give the same label file bytes. model: 'rays' or 'analytic'; resolution: the "
        "longest segment (default: the roadmap's motion-check resolution). Releases the GIL; "
        "Ctrl-C stops it (KeyboardInterrupt).");
}

}  // namespace privmap::python
