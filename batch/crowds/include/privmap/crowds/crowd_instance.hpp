#pragma once
// One crowd instance on a roadmap built without the crowd (docs/architecture.md):
// the people are placed, the roadmap edges they stand on are masked as blocked, the rest are
// labelled with occlusion on and off, and the same queries (valid among this crowd) are
// answered on both labels. The roadmap is never rebuilt.
//
// What makes an instance cheap is EdgeEnvelopes, computed once per roadmap: per edge, a box
// holding every robot sphere at every motion-check state, and a box holding every camera apex
// at the label midpoints. Only edges whose robot box meets a person's box are motion-checked
// against the crowd; only edges whose camera box comes within range + radius of some privacy
// sphere are labelled (every other segment provably sees nobody, so its label is exact), from
// camera poses cached with the envelopes (no FK per crowd), and with occlusion on only where the
// occlusion-free labels see someone (occlusion only ever hides, so elsewhere it sees nobody).

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "privmap/labels/edge_labeller.hpp"
#include "privmap/labels/label_file.hpp"
#include "privmap/roadmap/roadmap_file.hpp"
#include "privmap/scenes/loaded_scene.hpp"
#include "privmap/scenes/scene.hpp"
#include "privmap/sweep/sweep.hpp"

namespace privmap::batch {

/// Per-vertex and per-edge bounds of the robot and of its camera along a roadmap.
struct EdgeEnvelopes {
  std::vector<Eigen::AlignedBox3d> vertex_robot;  ///< every robot sphere at the vertex
  std::vector<Eigen::AlignedBox3d> edge_robot;    ///< … at every motion-check state of the edge
  std::vector<Eigen::AlignedBox3d> edge_camera;   ///< the camera apex at every label midpoint
  MidpointPoses midpoints;  ///< the camera poses themselves: labelling needs no FK
};

/// `checker`: the environment's (its robot, group and fixed joints); motion checks at
/// `motion_resolution`, label midpoints at `label_resolution`. Parallel over edges.
EdgeEnvelopes edgeEnvelopes(const roadmap::RoadmapGraph& graph,
                            const roadmap::ConfigurationChecker& checker, double motion_resolution,
                            double label_resolution, std::size_t threads);

/// The environment with a crowd added: its humans after the environment's, privacy regions in
/// the order a scene file with the same people would give (every human's, then free ones).
scenes::Scene sceneWithCrowd(const scenes::Scene& environment, const scenes::CrowdSpec& crowd);

/// A person's bounding box (their mesh as placed): what the mask and the nested crowds cull by.
Eigen::AlignedBox3d personBox(const scenes::Human& person);

/// Which vertices and edges the crowd blocks: a vertex where the robot collides with someone,
/// every edge at such a vertex, and every edge whose motion (checked at the roadmap's
/// resolution) passes through someone. Only vertices and edges whose robot boxes meet a new
/// person's box are checked (`people`: the crowd's humans).
struct CrowdMask {
  std::vector<std::uint8_t> vertex_blocked, edge_blocked;
  std::size_t blocked_edges = 0, checked_edges = 0;
};
CrowdMask maskCrowd(const roadmap::RoadmapGraph& graph, const EdgeEnvelopes& envelopes,
                    const roadmap::ConfigurationChecker& crowd_checker,
                    const std::vector<scenes::Human>& people, double resolution,
                    std::size_t threads);

/// Labels of a crowd instance: `active` edges only (the others see nobody), from the cached
/// midpoint poses; with occlusion, only edges whose occlusion-free labels see someone.
struct CrowdLabels {
  EdgeLabels with_occlusion, without_occlusion;
  LabelStats stats_with, stats_without;
};
CrowdLabels labelCrowd(const roadmap::RoadmapGraph& graph, const EdgeEnvelopes& envelopes,
                       std::span<const std::uint8_t> active, const EdgeLabeller& with_occlusion,
                       const EdgeLabeller& without_occlusion, std::size_t threads);

/// Edges worth labelling: not blocked, and some camera apex along them within range + radius
/// of some privacy sphere.
std::vector<std::uint8_t> edgesInReach(const EdgeEnvelopes& envelopes, const CrowdMask& mask,
                                       const scenes::Scene& scene);

/// One (query, weight, planner) answer of an instance, the path measured with both models.
struct CrowdRun {
  std::size_t query = 0;
  double weight = 0.0;
  bool planned_with_occlusion = true;
  bool solved = false;
  double length = 0.0, length_ratio = 0.0;
  double violation_fraction = 0.0;             ///< as the occlusion-aware camera sees the path
  double violation_fraction_unoccluded = 0.0;  ///< the same path, occlusion-free model
  double exposure = 0.0;
  std::size_t path_vertices = 0;
  std::uint8_t ends_in_view = 0;  ///< occlusion-aware
};

struct CrowdInstanceStats {
  std::size_t size = 0;
  std::uint64_t seed = 0;
  std::size_t people = 0, edges = 0, blocked_edges = 0, checked_edges = 0, labelled_edges = 0;
  double mask_seconds = 0.0, label_seconds = 0.0, query_seconds = 0.0, search_seconds = 0.0;
  std::uint64_t segments = 0, rays_traced = 0;
  double violating_length_fraction = 0.0, violating_length_fraction_unoccluded = 0.0;
};

struct CrowdInstanceSettings {
  std::size_t rays = 1024;
  double label_resolution = 0.05;
  std::vector<double> weights;
  std::size_t queries = 30;
  std::uint64_t query_seed = 1;
  std::size_t threads = 0;
};

/// A crowd instance's labels as a label file holds them (the blocked mask included).
struct CrowdLabelFile {
  LabelInfo info;
  EdgeLabels labels;
};

struct CrowdLayer;

/// Places the crowd (spec.count people by spec.seed), masks, labels (occlusion on and off)
/// and answers the queries on both labels. `environment`: the scene the roadmap was built in.
/// `keep` (may be null) receives the instance's two label files (with occlusion, then without).
/// `layer` (may be null): when it holds a smaller crowd of the same seed, its mask and labels
/// are extended rather than recomputed (nested_crowd.hpp: the same bits); either way it then
/// holds this instance, for the next.
std::vector<CrowdRun> runCrowdInstance(
    const scenes::LoadedScene& environment, const std::string& group,
    const roadmap::Roadmap& roadmap, const EdgeEnvelopes& envelopes, const scenes::CrowdSpec& spec,
    const CrowdInstanceSettings& settings, CrowdInstanceStats& stats,
    std::vector<CrowdLabelFile>* keep = nullptr, CrowdLayer* layer = nullptr);

}  // namespace privmap::batch
