#pragma once
// The cameras-and-targets study (docs/cameras.md): the paper's last two risks, "multiple
// sensors and targeted data gathering among multiple regions", measured on one roadmap labelled
// through several cameras. No ray is traced beyond the queries' connections: every view is a
// focus of the cached labels (label_focus.hpp, sweep_focus.hpp).
//
//  - Cameras: the weights plan seeing through each camera alone and through all of them; every
//    path is measured through every view, so "how much more a second camera sees on the same
//    paths" and "how much more a double agent gets out of two" are paired numbers.
//  - Targets: for each view, person and violating weight, a double agent seeking that person
//    alone (the others ignored, or avoided with |w| of their own) against the untargeted double
//    agent of the same weight and view on the same queries: how much of the target each
//    captures and at what length. (A camera that sees everyone from everywhere, as the Fetch's
//    head camera over the counter does, leaves a targeted agent nothing to choose: the other
//    views show what targeting buys.)

#include <cstddef>
#include <string>
#include <vector>

#include "privmap/sweep/sweep_stage.hpp"

namespace privmap::batch {

/// One path, planned through `plan` (an index into SensorRun::views) at weights[weight].
struct CameraRecord {
  std::size_t query = 0, weight = 0, plan = 0;
  bool solved = false;
  double length = 0.0, length_ratio = 0.0;  ///< ratio: to the same plan's agnostic path
  std::vector<double> fraction;             ///< violation fraction through each view
};

/// A targeted double agent's path against the untargeted one of the same weight and query.
struct TargetRecord {
  std::size_t query = 0, weight = 0, view = 0, person = 0;
  bool avoids_others = false;  ///< the others weighted |w| (avoided), else ignored
  bool solved = false;
  double target_fraction = 0.0;             ///< the target's seen length / the path's length
  double others_fraction = 0.0;             ///< seeing someone else but not the target / length
  double length_ratio = 0.0;                ///< to the agnostic path of the query
  double untargeted_target_fraction = 0.0;  ///< the untargeted agent's capture of the target
  double untargeted_length_ratio = 0.0;
};

struct SensorRun : StageQueries {
  std::vector<std::string> cameras;  ///< the labels' cameras
  std::vector<std::string> views;    ///< each camera alone, then "a+b" (all of them)
  std::vector<std::string> people;   ///< the regions' names
  std::vector<double> weights, violating_weights;
  std::vector<CameraRecord> camera_records;  ///< query-major, then weight, then plan
  std::vector<TargetRecord> target_records;  ///< query-major, then weight, view, person, mode
  double seconds = 0.0;
};

/// Runs the study on labels of two or more cameras (InputError naming the labels otherwise,
/// and for labels without sightings). The settings' weights, queries, seed and threads apply;
/// their focus must be whole. Deterministic for any thread count.
SensorRun runSensorStage(const scenes::LoadedScene& scene, const roadmap::Roadmap& roadmap,
                         const LabelFile& labels, const SweepSettings& settings,
                         const Progress& progress = {}, const SweepInputNames& names = {});

/// "2 cameras, 3 people, 100 queries x 7 weights: wrist alone sees 2.1% ..., 1.2 s"
std::string describeSensors(const SensorRun& run);

}  // namespace privmap::batch
