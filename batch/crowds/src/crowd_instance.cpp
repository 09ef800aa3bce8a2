#include "privmap/crowds/crowd_instance.hpp"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <chrono>
#include <set>
#include <string>

#include "privmap/crowds/nested_crowd.hpp"
#include "privmap/foundation/input_error.hpp"
#include "privmap/foundation/stopwatch.hpp"
#include "privmap/foundation/thread_arena.hpp"
#include "privmap/kernels/kinematic_tree.hpp"
#include "privmap/roadmap/motion_validation.hpp"
#include "privmap/roadmap/state_space.hpp"
#include "privmap/scenes/crowd.hpp"
#include "privmap/scenes/mesh_loader.hpp"
#include "privmap/scenes/occluders.hpp"
#include "privmap/scenes/scene_hash.hpp"

namespace privmap::batch {

namespace {

using Box = Eigen::AlignedBox3d;

/// FK scratch for the envelopes.
struct PoseScratch {
  roadmap::ConfigurationChecker::Workspace ws;
  std::vector<double> q;
};

/// Grows `box` by every robot sphere at group configuration q.
void placeRobot(const roadmap::ConfigurationChecker& checker,
                roadmap::ConfigurationChecker::Workspace& ws, std::span<const double> q, Box& box) {
  checker.toFull(q, ws.full);
  kernels::forwardKinematics(checker.robot().tree(), ws.full.data(), ws.link_poses.data());
  const auto& spheres = checker.robot().spheres();
  kernels::placeSpheres(spheres, ws.link_poses.data(), ws.spheres);
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    const Eigen::Vector3d c(ws.spheres.x[i], ws.spheres.y[i], ws.spheres.z[i]);
    const Eigen::Vector3d r = Eigen::Vector3d::Constant(ws.spheres.r[i]);
    box.extend(c - r);
    box.extend(c + r);
  }
}

bool meetsAny(const Box& box, const std::vector<Box>& others) {
  for (const Box& o : others)
    if (box.intersects(o)) return true;
  return false;
}

/// The motion check of the roadmap (the same interior states as roadmap::motionValid), but only
/// states whose robot box meets a person's are checked in full: the environment was valid
/// everywhere along the edge when the roadmap was built, so only the new people can block it.
bool motionClearOfPeople(const roadmap::ConfigurationChecker& checker, roadmap::MotionWorkspace& ws,
                         std::span<const double> a, std::span<const double> b, double length,
                         double resolution, const std::vector<Box>& people) {
  const std::size_t n = roadmap::motionSegments(length, resolution);
  const double inv = 1.0 / static_cast<double>(n);
  for (std::size_t i = 1; i < n; ++i) {
    roadmap::interpolate(a, b, static_cast<double>(i) * inv, ws.q);
    Box robot;
    placeRobot(checker, ws.checker, ws.q, robot);
    if (meetsAny(robot, people) && !checker.isValid(ws.q, ws.checker)) return false;
  }
  return true;
}

}  // namespace

Box personBox(const scenes::Human& h) {
  Box box;
  for (const Eigen::Vector3f& v : scenes::loadMeshCached(h.mesh).vertices)
    box.extend(h.pose * (h.scale * v.cast<double>()));
  return box;
}

EdgeEnvelopes edgeEnvelopes(const roadmap::RoadmapGraph& graph,
                            const roadmap::ConfigurationChecker& checker, double motion_resolution,
                            double label_resolution, std::size_t threads) {
  EdgeEnvelopes e;
  e.vertex_robot.resize(graph.vertexCount());
  e.edge_robot.resize(graph.edgeCount());
  e.edge_camera.resize(graph.edgeCount());
  tbb::enumerable_thread_specific<PoseScratch> scratch([&] {
    return PoseScratch{checker.makeWorkspace(), std::vector<double>(graph.dimension())};
  });
  runWithThreads(threads, [&] {
    tbb::parallel_for(std::size_t{0}, graph.vertexCount(), [&](std::size_t v) {
      placeRobot(checker, scratch.local().ws, graph.state(v), e.vertex_robot[v]);
    });
  });
  runWithThreads(threads, [&] {
    tbb::parallel_for(std::size_t{0}, graph.edgeCount(), [&](std::size_t edge) {
      PoseScratch& s = scratch.local();
      const auto a = graph.state(graph.source(edge)), b = graph.state(graph.target(edge));
      const double length = graph.length(edge);
      // Every state the motion check visits, endpoints included.
      const std::size_t n = roadmap::motionSegments(length, motion_resolution);
      Box robot;
      for (std::size_t i = 0; i <= n; ++i) {
        roadmap::interpolate(a, b, static_cast<double>(i) / static_cast<double>(n), s.q);
        placeRobot(checker, s.ws, s.q, robot);
      }
      e.edge_robot[edge] = robot;
    });
  });
  // The camera at every midpoint the labeller visits (FK once, kept for labelling).
  e.midpoints = midpointPoses(graph, checker, label_resolution, threads);
  runWithThreads(threads, [&] {
    tbb::parallel_for(std::size_t{0}, graph.edgeCount(), [&](std::size_t edge) {
      Box camera;
      for (std::uint64_t i = e.midpoints.offsets[edge]; i < e.midpoints.offsets[edge + 1]; ++i)
        camera.extend(e.midpoints.apex[i]);
      e.edge_camera[edge] = camera;
    });
  });
  return e;
}

CrowdLabels labelCrowd(const roadmap::RoadmapGraph& graph, const EdgeEnvelopes& envelopes,
                       std::span<const std::uint8_t> active, const EdgeLabeller& with_occlusion,
                       const EdgeLabeller& without_occlusion, std::size_t threads) {
  CrowdLabels l;
  l.without_occlusion = labelRoadmap(graph, without_occlusion, threads, {}, &l.stats_without,
                                     active, &envelopes.midpoints);
  std::vector<std::uint8_t> seen(graph.edgeCount(), 0);
  for (std::size_t e = 0; e < seen.size(); ++e) seen[e] = l.without_occlusion.violating[e] > 0;
  l.with_occlusion =
      labelRoadmap(graph, with_occlusion, threads, {}, &l.stats_with, seen, &envelopes.midpoints);
  return l;
}

scenes::Scene sceneWithCrowd(const scenes::Scene& environment, const scenes::CrowdSpec& crowd) {
  scenes::Scene s = environment;
  for (scenes::Human& h : scenes::generateCrowd(
           crowd, environment.humans, environment.file.string() + ": crowd", environment.obstacles))
    s.humans.push_back(std::move(h));
  s.regions.clear();
  for (std::size_t i = 0; i < s.humans.size(); ++i) {
    const scenes::Human& h = s.humans[i];
    s.regions.push_back({h.name, h.headCenter(), h.privacy_radius, static_cast<std::int32_t>(i)});
  }
  for (const scenes::PrivacyRegion& r : environment.regions)
    if (r.human < 0) s.regions.push_back(r);
  // The environment's names are unique (loadScene); a generated one may still take one of them.
  std::set<std::string> names;
  for (const scenes::PrivacyRegion& r : s.regions)
    if (!names.insert(r.name).second)
      throw InputError(environment.file.string() + ": crowd: the generated person '" + r.name +
                       "' takes the name of a privacy region of the scene (rename that one)");
  s.crowd = crowd;
  return s;
}

CrowdMask maskCrowd(const roadmap::RoadmapGraph& graph, const EdgeEnvelopes& envelopes,
                    const roadmap::ConfigurationChecker& crowd_checker,
                    const std::vector<scenes::Human>& people, double resolution,
                    std::size_t threads) {
  std::vector<Box> boxes;
  for (const scenes::Human& h : people) boxes.push_back(personBox(h));
  CrowdMask mask;
  mask.vertex_blocked.assign(graph.vertexCount(), 0);
  mask.edge_blocked.assign(graph.edgeCount(), 0);
  tbb::enumerable_thread_specific<roadmap::MotionWorkspace> workspaces(
      [&] { return roadmap::MotionWorkspace(crowd_checker); });
  runWithThreads(threads, [&] {
    tbb::parallel_for(std::size_t{0}, graph.vertexCount(), [&](std::size_t v) {
      if (!meetsAny(envelopes.vertex_robot[v], boxes)) return;
      mask.vertex_blocked[v] = !crowd_checker.isValid(graph.state(v), workspaces.local().checker);
    });
  });
  std::vector<std::uint8_t> checked(graph.edgeCount(), 0);
  runWithThreads(threads, [&] {
    tbb::parallel_for(std::size_t{0}, graph.edgeCount(), [&](std::size_t e) {
      const std::uint32_t a = graph.source(e), b = graph.target(e);
      if (mask.vertex_blocked[a] || mask.vertex_blocked[b]) {
        mask.edge_blocked[e] = 1;
        return;
      }
      if (!meetsAny(envelopes.edge_robot[e], boxes)) return;
      checked[e] = 1;
      mask.edge_blocked[e] =
          !motionClearOfPeople(crowd_checker, workspaces.local(), graph.state(a), graph.state(b),
                               graph.length(e), resolution, boxes);
    });
  });
  for (std::size_t e = 0; e < graph.edgeCount(); ++e) {
    mask.blocked_edges += mask.edge_blocked[e];
    mask.checked_edges += checked[e];
  }
  return mask;
}

std::vector<std::uint8_t> edgesInReach(const EdgeEnvelopes& envelopes, const CrowdMask& mask,
                                       const scenes::Scene& scene) {
  std::vector<std::uint8_t> active(envelopes.edge_camera.size(), 0);
  for (std::size_t e = 0; e < active.size(); ++e) {
    if (mask.edge_blocked[e]) continue;
    for (const scenes::PrivacyRegion& r : scene.regions) {
      const double reach = scene.camera.range + r.radius;
      if (envelopes.edge_camera[e].squaredExteriorDistance(r.center) <= reach * reach) {
        active[e] = 1;
        break;
      }
    }
  }
  return active;
}

namespace {

/// A grown crowd's mask: what its new people block (`mask`) and what the smaller crowd blocked.
void extendMask(CrowdMask& mask, const CrowdMask& smaller) {
  mask.blocked_edges = 0;
  for (std::size_t v = 0; v < mask.vertex_blocked.size(); ++v)
    mask.vertex_blocked[v] |= smaller.vertex_blocked[v];
  for (std::size_t e = 0; e < mask.edge_blocked.size(); ++e) {
    mask.edge_blocked[e] |= smaller.edge_blocked[e];
    mask.blocked_edges += mask.edge_blocked[e];
  }
}

/// The instance's two label files (with occlusion, then without), its blocked edges with them.
void keepLabelFiles(const scenes::Scene& crowd, const roadmap::Roadmap& roadmap,
                    const CrowdLabels& labels, const CrowdMask& mask,
                    const kernels::VisibilitySettings& with,
                    const kernels::VisibilitySettings& without, double resolution,
                    std::vector<CrowdLabelFile>& keep) {
  for (const auto* v : {&with, &without}) {
    CrowdLabelFile f;
    f.info.roadmap_checksum = roadmap.checksum;
    f.info.visibility_hash = scenes::visibilityHash(crowd, *v);
    f.info.visibility = *v;
    f.info.resolution = resolution;
    for (const scenes::PrivacyRegion& r : crowd.regions) f.info.regions.push_back(r.name);
    f.labels = v == &with ? labels.with_occlusion : labels.without_occlusion;
    f.labels.blocked = mask.edge_blocked;
    keep.push_back(std::move(f));
  }
}

/// Share of the open (unblocked) roadmap length that each model labels violating.
void recordViolatingShares(const roadmap::RoadmapGraph& graph, const CrowdMask& mask,
                           const EdgeMeasures& on, const EdgeMeasures& off,
                           CrowdInstanceStats& stats) {
  double open_length = 0.0, v_on = 0.0, v_off = 0.0;
  for (std::size_t e = 0; e < graph.edgeCount(); ++e) {
    if (mask.edge_blocked[e]) continue;
    open_length += on.length[e];
    v_on += on.violation[e];
    v_off += off.violation[e];
  }
  stats.violating_length_fraction = open_length > 0 ? v_on / open_length : 0.0;
  stats.violating_length_fraction_unoccluded = open_length > 0 ? v_off / open_length : 0.0;
}

/// Both camera models of one instance: their edge lengths and the same queries labelled by each.
struct ModelPair {
  const EdgeMeasures &on, &off;
  const std::vector<SweepQuery>&queries_on, &queries_off;
};

/// One answered (query, weight) as a crowd run, the path measured with both models.
CrowdRun crowdRun(const SweepResult& result, std::size_t qi, std::size_t w, double weight,
                  bool occlusion, const ModelPair& m) {
  const PathRecord& r = result.at(qi, w);
  CrowdRun run;
  run.query = qi;
  run.weight = weight;
  run.planned_with_occlusion = occlusion;
  run.solved = r.solved;
  run.ends_in_view =
      static_cast<std::uint8_t>(m.queries_on[qi].start.in_view + m.queries_on[qi].goal.in_view);
  if (!r.solved) return run;
  const PathMeasure planned{r.length, r.violation, r.exposure};
  const PathMeasure seen = occlusion ? planned : measurePath(r, m.on, m.queries_on[qi]);
  const PathMeasure unoccluded = occlusion ? measurePath(r, m.off, m.queries_off[qi]) : planned;
  run.length = r.length;
  run.length_ratio = result.lengthRatio(qi, w);
  run.violation_fraction = r.length > 0 ? seen.violation / r.length : 0.0;
  run.violation_fraction_unoccluded = r.length > 0 ? unoccluded.violation / r.length : 0.0;
  run.exposure = seen.exposure;
  run.path_vertices = r.vertices.size();
  return run;
}

/// Every query at every weight, planned on each model's labels in turn (occlusion first).
std::vector<CrowdRun> answerOnBothModels(const roadmap::RoadmapGraph& graph, std::size_t regions,
                                         const ModelPair& m, const CrowdMask& mask,
                                         const CrowdInstanceSettings& settings) {
  std::vector<CrowdRun> runs;
  for (const bool occlusion : {true, false}) {
    const auto& queries = occlusion ? m.queries_on : m.queries_off;
    const SweepResult result = runSweep(graph, occlusion ? m.on : m.off, regions, queries,
                                        settings.weights, settings.threads, mask.edge_blocked);
    for (std::size_t qi = 0; qi < queries.size(); ++qi)
      for (std::size_t w = 0; w < settings.weights.size(); ++w)
        runs.push_back(crowdRun(result, qi, w, settings.weights[w], occlusion, m));
  }
  return runs;
}

}  // namespace

std::vector<CrowdRun> runCrowdInstance(const scenes::LoadedScene& environment,
                                       const std::string& group, const roadmap::Roadmap& roadmap,
                                       const EdgeEnvelopes& envelopes,
                                       const scenes::CrowdSpec& spec,
                                       const CrowdInstanceSettings& settings,
                                       CrowdInstanceStats& stats, std::vector<CrowdLabelFile>* keep,
                                       CrowdLayer* layer) {
  const auto& graph = roadmap.graph;
  const scenes::LoadedScene crowd =
      scenes::LoadedScene::fromScene(sceneWithCrowd(environment.scene, spec), environment.device);
  const std::vector<scenes::Human> people(
      crowd.scene.humans.begin() + static_cast<std::ptrdiff_t>(environment.scene.humans.size()),
      crowd.scene.humans.end());
  const roadmap::ConfigurationChecker checker = crowd.checker(group);
  stats.size = spec.count;
  stats.seed = spec.seed;
  stats.people = people.size();
  stats.edges = graph.edgeCount();
  // A smaller crowd of this seed is this crowd's first people (nested_crowd.hpp).
  const bool grows = layer && layer->seed == spec.seed && layer->size <= spec.count &&
                     layer->mask.edge_blocked.size() == graph.edgeCount();
  const std::vector<scenes::Human> new_people(
      people.begin() + static_cast<std::ptrdiff_t>(grows ? layer->size : 0), people.end());

  auto t = Clock::now();
  CrowdMask mask =
      maskCrowd(graph, envelopes, checker, new_people, roadmap.info.resolution, settings.threads);
  if (grows) extendMask(mask, layer->mask);
  stats.mask_seconds = secondsSince(t);
  stats.blocked_edges = mask.blocked_edges;
  stats.checked_edges = mask.checked_edges;

  t = Clock::now();
  const std::vector<std::uint8_t> active = edgesInReach(envelopes, mask, crowd.scene);
  // Growing, only edges near the new people are labelled; the others keep the smaller crowd's.
  std::vector<std::uint8_t> relabel = active, take_fresh(active.size(), 1);
  if (grows) {
    const std::vector<std::uint8_t> near = edgesNearNewPeople(envelopes, crowd.scene, new_people);
    for (std::size_t e = 0; e < active.size(); ++e) {
      relabel[e] = active[e] && near[e];
      take_fresh[e] = !active[e] || near[e];
    }
  }
  kernels::VisibilitySettings with, without;
  with.rays = without.rays = settings.rays;
  without.occlusion = false;
  const auto kernel_on = scenes::visibilityKernel(crowd.scene, crowd.device, with);
  const auto kernel_off = scenes::visibilityKernel(crowd.scene, crowd.device, without);
  const EdgeLabeller on(checker, kernel_on, settings.label_resolution);
  const EdgeLabeller off(checker, kernel_off, settings.label_resolution);
  CrowdLabels labels = labelCrowd(graph, envelopes, relabel, on, off, settings.threads);
  std::vector<std::string> regions;
  for (const scenes::PrivacyRegion& r : crowd.scene.regions) regions.push_back(r.name);
  if (grows) {
    const std::vector<std::uint32_t> map = regionMap(layer->regions, regions);
    labels.with_occlusion =
        spliceLabels(labels.with_occlusion, layer->labels.with_occlusion, take_fresh, map);
    labels.without_occlusion =
        spliceLabels(labels.without_occlusion, layer->labels.without_occlusion, take_fresh, map);
  }
  stats.label_seconds = secondsSince(t);
  for (std::size_t e = 0; e < active.size(); ++e) {
    stats.labelled_edges += relabel[e];
    if (relabel[e]) stats.segments += labels.with_occlusion.segments[e];
  }
  stats.rays_traced = labels.stats_with.rays_traced + labels.stats_without.rays_traced;
  if (keep)
    keepLabelFiles(crowd.scene, roadmap, labels, mask, with, without, settings.label_resolution,
                   *keep);
  const EdgeMeasures m_on(graph, labels.with_occlusion, on.bundleRays());
  const EdgeMeasures m_off(graph, labels.without_occlusion, off.bundleRays());
  recordViolatingShares(graph, mask, m_on, m_off, stats);

  // The same queries for both models: drawn and connected among this crowd, labelled twice.
  t = Clock::now();
  QueryOptions q;
  q.count = settings.queries;
  q.seed = settings.query_seed;
  q.threads = settings.threads;
  q.blocked_vertices = mask.vertex_blocked;
  const auto queries_on = makeQueries(graph, on, roadmap.info.resolution, q);
  const auto queries_off = relabelQueries(queries_on, graph, off, q);
  stats.query_seconds = secondsSince(t);

  t = Clock::now();
  const ModelPair models{m_on, m_off, queries_on, queries_off};
  std::vector<CrowdRun> runs =
      answerOnBothModels(graph, crowd.scene.regions.size(), models, mask, settings);
  stats.search_seconds = secondsSince(t);
  if (layer)
    *layer = {spec.count, spec.seed, std::move(regions), std::move(mask), std::move(labels)};
  return runs;
}

}  // namespace privmap::batch
