// privmap.Scene, privmap.Roadmap and build_roadmap.

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <optional>

#include "arrays.hpp"
#include "bindings.hpp"
#include "handles.hpp"
#include "interruptible_call.hpp"
#include "privmap/roadmap/roadmap_builder.hpp"
#include "privmap/scenes/scene_hash.hpp"

namespace py = pybind11;

namespace privmap::python {

namespace {

py::list regionList(const scenes::Scene& scene) {
  py::list regions;
  for (const scenes::PrivacyRegion& r : scene.regions) {
    py::dict region;
    region["name"] = r.name;
    region["center"] = py::make_tuple(r.center.x(), r.center.y(), r.center.z());
    region["radius"] = r.radius;
    region["human"] = r.human >= 0 ? py::object(py::str(scene.humans[r.human].name)) : py::none();
    regions.append(std::move(region));
  }
  return regions;
}

/// A roadmap built in memory, with the checksum its file will have (the identity its labels
/// record), from the same bytes saveRoadmap writes.
std::shared_ptr<const roadmap::Roadmap> sealed(const roadmap::RoadmapInfo& info,
                                               const roadmap::RoadmapGraph& graph) {
  return std::make_shared<const roadmap::Roadmap>(
      roadmap::parseRoadmap(roadmap::serializeRoadmap(info, graph), "roadmap"));
}

RoadmapHandle buildRoadmap(const SceneHandle& scene, const std::string& group,
                           std::optional<double> vertices, std::uint64_t seed,
                           const std::string& builder, std::size_t threads, bool allow_large,
                           const py::object& progress) {
  roadmap::RoadmapSettings settings;
  settings.allow_large = allow_large;
  if (vertices) {
    require(roadmap::checkVertexCount(*vertices, allow_large), "vertices", kPythonLiftHint);
    settings.vertices = static_cast<std::size_t>(*vertices);
  }
  settings.seed = seed;
  settings.builder = roadmap::parseBuilder(builder, "builder");
  settings.threads = threads;
  const scenes::LoadedScene& loaded = *scene.scene;
  const roadmap::ConfigurationChecker checker = loaded.checker(group);
  const ContentHash hash = scenes::validityHash(loaded.scene, group);
  auto built = callInterruptibly(
      [&](const Progress& p) { return roadmap::buildRoadmap(checker, settings, hash, p); },
      progress);
  return {sealed(built.info, built.graph), "roadmap"};
}

}  // namespace

void bindSceneAndRoadmap(py::module_& m) {
  py::class_<SceneHandle, std::shared_ptr<SceneHandle>>(
      m, "Scene",
      "A scene file loaded for work: robot, obstacles, people, privacy regions, camera.")
      .def_static(
          "load",
          [](const std::filesystem::path& file) {
            py::gil_scoped_release release;
            return SceneHandle{
                std::make_shared<const scenes::LoadedScene>(scenes::LoadedScene::load(file)),
                file.string()};
          },
          py::arg("file"),
          "Reads a scene YAML file (meshes through assimp) and builds its collision world and "
          "occluders. InputError names the file, the line and the field.")
      .def_property_readonly("file", [](const SceneHandle& s) { return s.scene->scene.file; })
      .def_property_readonly(
          "groups", [](const SceneHandle& s) { return s.scene->scene.groups; },
          "The planning groups the scene is set up for.")
      .def_property_readonly(
          "regions", [](const SceneHandle& s) { return regionList(s.scene->scene); },
          "The privacy regions in index order: dicts of name, center, radius, human (or None).")
      .def_property_readonly(
          "camera",
          [](const SceneHandle& s) {
            py::dict camera;
            camera["fov_deg"] = s.scene->scene.camera.fov_deg;
            camera["range"] = s.scene->scene.camera.range;
            return camera;
          },
          "The camera cone: full field of view (degrees) and range (metres).")
      .def("__repr__", [](const SceneHandle& s) { return "<privmap.Scene " + s.label + ">"; });

  py::class_<RoadmapHandle, std::shared_ptr<RoadmapHandle>>(
      m, "Roadmap",
      "A PRM* roadmap of one planning group as flat arrays. The arrays are read-only views of "
      "the loaded roadmap (no copy): .base is this object.")
      .def_static(
          "load",
          [](const std::filesystem::path& file) {
            py::gil_scoped_release release;
            return RoadmapHandle{
                std::make_shared<const roadmap::Roadmap>(roadmap::loadRoadmap(file)),
                file.string()};
          },
          py::arg("file"),
          "Reads and checks a roadmap file (InputError for a missing, corrupt or truncated one).")
      .def(
          "save",
          [](const RoadmapHandle& r, const std::filesystem::path& file) {
            py::gil_scoped_release release;
            return roadmap::saveRoadmap(file, r.roadmap->info, r.roadmap->graph);
          },
          py::arg("file"), "Writes the roadmap file atomically; returns its size in bytes.")
      .def_property_readonly("group", [](const RoadmapHandle& r) { return r.roadmap->info.group; })
      .def_property_readonly("joints",
                             [](const RoadmapHandle& r) { return r.roadmap->info.joints; })
      .def_property_readonly("lower", [](const RoadmapHandle& r) { return r.roadmap->info.lower; })
      .def_property_readonly("upper", [](const RoadmapHandle& r) { return r.roadmap->info.upper; })
      .def_property_readonly("resolution",
                             [](const RoadmapHandle& r) { return r.roadmap->info.resolution; })
      .def_property_readonly("seed", [](const RoadmapHandle& r) { return r.roadmap->info.seed; })
      .def_property_readonly("builder",
                             [](const RoadmapHandle& r) {
                               return std::string(roadmap::builderName(r.roadmap->info.builder));
                             })
      .def_property_readonly(
          "scene_hash", [](const RoadmapHandle& r) { return r.roadmap->info.scene_hash.hex(); })
      .def_property_readonly("checksum",
                             [](const RoadmapHandle& r) { return r.roadmap->checksum.hex(); })
      .def_property_readonly("vertex_count",
                             [](const RoadmapHandle& r) { return r.roadmap->graph.vertexCount(); })
      .def_property_readonly("edge_count",
                             [](const RoadmapHandle& r) { return r.roadmap->graph.edgeCount(); })
      .def_property_readonly(
          "vertices",
          [](py::object self) {
            const auto& g = self.cast<const RoadmapHandle&>().roadmap->graph;
            return view(g.states(), g.dimension(), self);
          },
          "N x d float64 view: vertex v's configuration in the order of `joints`.")
      .def_property_readonly(
          "offsets",
          [](py::object self) {
            return view(self.cast<const RoadmapHandle&>().roadmap->graph.offsets(), self);
          },
          "CSR offsets (N + 1, uint64 view): vertex v's arcs are offsets[v]:offsets[v+1].")
      .def_property_readonly(
          "targets",
          [](py::object self) {
            return view(self.cast<const RoadmapHandle&>().roadmap->graph.targets(), self);
          },
          "CSR targets (2E, uint32 view), ascending per vertex.")
      .def_property_readonly(
          "arc_lengths",
          [](py::object self) {
            return view(self.cast<const RoadmapHandle&>().roadmap->graph.lengths(), self);
          },
          "CSR arc lengths (2E, float64 view): each edge's length on both of its arcs.")
      .def_property_readonly(
          "edges",
          [](const RoadmapHandle& r) {
            const auto& g = r.roadmap->graph;
            py::array_t<std::uint32_t> edges({g.edgeCount(), std::size_t{2}});
            auto out = edges.mutable_unchecked<2>();
            for (std::size_t e = 0; e < g.edgeCount(); ++e) {
              out(e, 0) = g.source(e);
              out(e, 1) = g.target(e);
            }
            return edges;
          },
          "E x 2 uint32 (computed): edge e joins edges[e, 0] < edges[e, 1], in the canonical edge "
          "order that labels use.")
      .def_property_readonly(
          "lengths",
          [](const RoadmapHandle& r) {
            const auto& g = r.roadmap->graph;
            py::array_t<double> lengths(g.edgeCount());
            auto out = lengths.mutable_unchecked<1>();
            for (std::size_t e = 0; e < g.edgeCount(); ++e) out(e) = g.length(e);
            return lengths;
          },
          "Each edge's length L (E, computed from the arcs).")
      .def("__repr__", [](const RoadmapHandle& r) {
        return "<privmap.Roadmap " + r.roadmap->info.group + ": " +
               std::to_string(r.roadmap->graph.vertexCount()) + " vertices, " +
               std::to_string(r.roadmap->graph.edgeCount()) + " edges>";
      });

  m.def("build_roadmap", &buildRoadmap, py::arg("scene"), py::arg("group"), py::kw_only(),
        py::arg("vertices") = py::none(), py::arg("seed") = 1, py::arg("builder") = "parallel",
        py::arg("threads") = 0, py::arg("allow_large") = false, py::arg("progress") = py::none(),
        "Builds a PRM* roadmap of `group` (as `privmap roadmap`: the same settings give the same "
        "file bytes). Releases the GIL; Ctrl-C stops it (KeyboardInterrupt).");
}

}  // namespace privmap::python
