#include "privmap/view/viewer_page.hpp"

#include <cstdlib>
#include <map>
#include <nlohmann/json.hpp>

#include "privmap/foundation/atomic_file.hpp"
#include "privmap/foundation/input_error.hpp"

namespace privmap::view {

namespace {

namespace fs = std::filesystem;
// Floats: the page draws in single precision, and their shortest text is half a double's.
using json = nlohmann::basic_json<std::map, std::vector, std::string, bool, std::int64_t,
                                  std::uint64_t, float>;

fs::path folderFrom(const char* variable, const char* fallback) {
  const char* value = std::getenv(variable);
  return value && *value ? fs::path(value) : fs::path(fallback);
}

std::string readAsset(const fs::path& folder, const std::string& name, const char* variable) {
  const fs::path file = folder / name;
  std::error_code ec;
  if (!fs::is_regular_file(file, ec))
    throw InputError(file.string() + ": missing (the viewer needs it; set " + variable +
                     " to the folder that has it)");
  return readWholeFile(file, "viewer asset");
}

json vec(const Eigen::Vector3d& v) { return {float(v.x()), float(v.y()), float(v.z())}; }
json colour(const Colour& c) { return {c[0], c[1], c[2]}; }

json meshJson(const ViewMesh& m) {
  json positions = json::array(), indices = json::array();
  for (const Eigen::Vector3f& v : m.mesh.vertices)
    for (int i = 0; i < 3; ++i) positions.push_back(v[i]);
  for (const auto& t : m.mesh.triangles)
    for (const std::uint32_t i : t) indices.push_back(i);
  return {{"name", m.name},
          {"kind", m.kind == ViewMesh::Kind::Human ? "human" : "obstacle"},
          {"human", m.human},
          {"colour", colour(m.colour)},
          {"positions", std::move(positions)},
          {"indices", std::move(indices)}};
}

/// Pose of a link as [x, y, z, qx, qy, qz, qw] (floats: the page needs no more).
void appendPose(json& out, const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond q(pose.rotation());
  for (const double v : {pose.translation().x(), pose.translation().y(), pose.translation().z(),
                         q.x(), q.y(), q.z(), q.w()})
    out.push_back(static_cast<float>(v));
}

/// The links the page draws: those with spheres and the camera's.
std::vector<std::size_t> drawnLinks(const ViewScene& scene) {
  std::vector<bool> drawn(scene.links.size(), false);
  for (const ViewSphere& s : scene.spheres) drawn[s.link] = true;
  drawn[scene.camera.link] = true;
  std::vector<std::size_t> out;
  for (std::size_t l = 0; l < drawn.size(); ++l)
    if (drawn[l]) out.push_back(l);
  return out;
}

json robotJson(const ViewScene& scene, const std::vector<std::size_t>& links) {
  json names = json::array(), rest = json::array(), spheres = json::array();
  std::vector<int> slot(scene.links.size(), -1);
  for (std::size_t i = 0; i < links.size(); ++i) {
    slot[links[i]] = static_cast<int>(i);
    names.push_back(scene.links[links[i]].name);
    appendPose(rest, scene.rest_poses[links[i]]);
  }
  for (const ViewSphere& s : scene.spheres)
    spheres.push_back({slot[s.link], float(s.center.x()), float(s.center.y()), float(s.center.z()),
                       float(s.radius)});
  const Eigen::Quaterniond q(scene.camera.in_link);
  return {{"links", std::move(names)},
          {"rest", std::move(rest)},
          {"spheres", std::move(spheres)},
          {"camera",
           {{"link", slot[scene.camera.link]},
            {"rotation", {q.x(), q.y(), q.z(), q.w()}},
            {"half_angle", scene.camera.half_angle},
            {"range", scene.camera.range}}}};
}

json pathJson(const PathTrack& t, const std::vector<std::size_t>& links) {
  json times = json::array(), poses = json::array(), seen = json::array();
  for (const double time : t.times) times.push_back(static_cast<float>(time));
  for (std::size_t k = 0; k < t.times.size(); ++k)
    for (const std::size_t l : links) appendPose(poses, t.pose(k, l));
  for (const auto& s : t.seen) seen.push_back(s);
  return {{"id", t.id},
          {"query", t.query},
          {"weight", t.weight},
          {"length", t.length},
          {"violation", t.violation},
          {"violation_fraction", t.violationFraction()},
          {"times", std::move(times)},
          {"poses", std::move(poses)},
          {"seen", std::move(seen)}};
}

/// The page's fixed files: ours, then three.js and its orbit controls.
std::vector<PageFile> assetFiles() {
  const fs::path three = folderFrom("PRIVMAP_THREE_DIR", "/usr/share/javascript/three");
  const fs::path assets = folderFrom("PRIVMAP_VIEW_ASSETS_DIR", PRIVMAP_VIEW_ASSETS_DIR);
  std::vector<PageFile> files;
  for (const char* name : {"index.html", "privmap_viewer.js", "privmap_viewer.css"})
    files.push_back({name, readAsset(assets, name, "PRIVMAP_VIEW_ASSETS_DIR")});
  files.push_back({"three/three.min.js", readAsset(three, "three.min.js", "PRIVMAP_THREE_DIR")});
  files.push_back({"three/OrbitControls.js", readAsset(three / "examples/js/controls",
                                                       "OrbitControls.js", "PRIVMAP_THREE_DIR")});
  return files;
}

}  // namespace

EdgeLayer roadmapEdgeLayer(const roadmap::Roadmap& roadmap, const batch::LabelFile& labels,
                           const roadmap::ConfigurationChecker& checker) {
  const roadmap::RoadmapGraph& g = roadmap.graph;
  std::vector<Eigen::Vector3f> at(g.vertexCount());
  for (std::size_t v = 0; v < g.vertexCount(); ++v) {
    const auto q = g.state(v);
    const std::vector<Eigen::Isometry3d> poses =
        linkPoses(checker, std::span<const double>(q.data(), q.size()));
    at[v] = poses[checker.group().camera.link].translation().cast<float>();
  }
  EdgeLayer layer;
  for (std::size_t e = 0; e < g.edgeCount(); ++e) {
    const batch::MotionMeasures m =
        labels.labels.measuresOf(e, g.length(e), labels.info.bundleRays());
    layer.from.push_back(at[g.source(e)]);
    layer.to.push_back(at[g.target(e)]);
    layer.violation_fraction.push_back(
        g.length(e) > 0.0 ? static_cast<float>(m.violation / g.length(e)) : 0.0f);
  }
  return layer;
}

std::string viewDataJson(const PageContent& content) {
  const ViewScene& scene = *content.scene;
  const std::vector<std::size_t> links = drawnLinks(scene);
  json meshes = json::array(), regions = json::array(), paths = json::array();
  for (const ViewMesh& m : scene.meshes) meshes.push_back(meshJson(m));
  for (const ViewRegion& r : scene.regions)
    regions.push_back({{"name", r.name},
                       {"center", vec(r.center)},
                       {"radius", r.radius},
                       {"human", r.human},
                       {"colour", colour(r.colour)}});
  for (const PathTrack& t : content.paths) paths.push_back(pathJson(t, links));
  json data = {{"format", "privmap-view"},
               {"version", 1},
               {"title", content.title},
               {"scene", scene.name},
               {"group", scene.group},
               {"floor", scene.floor},
               {"bounds", {vec(scene.bounds.min()), vec(scene.bounds.max())}},
               {"meshes", std::move(meshes)},
               {"regions", std::move(regions)},
               {"robot", robotJson(scene, links)},
               {"paths", std::move(paths)}};
  if (content.edges) {
    json lines = json::array(), fraction = json::array();
    for (std::size_t e = 0; e < content.edges->from.size(); ++e) {
      for (const Eigen::Vector3f& p : {content.edges->from[e], content.edges->to[e]})
        for (int i = 0; i < 3; ++i) lines.push_back(p[i]);
      fraction.push_back(content.edges->violation_fraction[e]);
    }
    data["edges"] = {{"lines", std::move(lines)}, {"violation_fraction", std::move(fraction)}};
  }
  return data.dump();
}

ContentHash viewerAssetsHash() {
  Hasher h;
  h.string("privmap viewer assets v1");
  for (const PageFile& f : assetFiles()) h.string(f.name).u64(f.bytes.size()).string(f.bytes);
  return h.digest();
}

std::vector<PageFile> viewerPage(const PageContent& content) {
  std::vector<PageFile> files = assetFiles();
  files.push_back({"view_data.js", "window.PRIVMAP_VIEW = " + viewDataJson(content) + ";\n"});
  return files;
}

}  // namespace privmap::view
