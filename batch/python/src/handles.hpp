#pragma once
// What the Python objects hold: the library's immutable values behind shared pointers, so an
// array handed to NumPy, a Labels object or a Sweep keeps what it refers to alive (each array's
// `.base` is the Python object that owns the buffer).

#include <memory>
#include <string>

#include "privmap/labels/label_file.hpp"
#include "privmap/roadmap/roadmap_file.hpp"
#include "privmap/scenes/loaded_scene.hpp"
#include "privmap/sweep/sweep.hpp"
#include "privmap/sweep/sweep_stage.hpp"

namespace privmap::python {

/// privmap.Scene: a scene file loaded for work (collision world and occluders built once).
struct SceneHandle {
  std::shared_ptr<const scenes::LoadedScene> scene;
  std::string label;  ///< how errors name it: the file as given
};

/// privmap.Roadmap: a roadmap file's contents, read or built, with the checksum its file has.
struct RoadmapHandle {
  std::shared_ptr<const roadmap::Roadmap> roadmap;
  std::string label;  ///< the file as given, or "roadmap" for one built in memory
};

/// privmap.Labels: a roadmap's edge labels and the per-edge lengths that follow from them.
struct LabelsHandle {
  std::shared_ptr<const batch::LabelFile> file;
  std::shared_ptr<const roadmap::Roadmap> roadmap;      ///< the roadmap they label
  std::shared_ptr<const batch::EdgeMeasures> measures;  ///< L, V, exposure per edge
  std::string label;                                    ///< the file as given, or "labels"

  LabelsHandle(std::shared_ptr<const batch::LabelFile> labels, const RoadmapHandle& of,
               std::string name);
  bool hasExposure() const noexcept { return file->info.bundleRays() > 0; }
};

}  // namespace privmap::python

namespace privmap::python {

/// The three inputs of a stage on labels as its errors name them.
inline batch::SweepInputNames inputNames(const SceneHandle& scene, const RoadmapHandle& roadmap,
                                         const LabelsHandle& labels) {
  return {scene.label, roadmap.label, labels.label};
}

}  // namespace privmap::python
