#include "privmap/view/gltf_writer.hpp"

#include <cstring>
#include <nlohmann/json.hpp>

#include "tessellation.hpp"

namespace privmap::view {

namespace {

using nlohmann::json;

// glTF's numeric constants (specification §5).
constexpr int kFloat = 5126, kUnsignedInt = 5125;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

/// The JSON document and its binary buffer as they are built.
class GltfBuilder {
 public:
  GltfBuilder() {
    doc_ = {{"asset", {{"version", "2.0"}, {"generator", "privmap"}}},
            {"scene", 0},
            {"scenes", json::array({json{{"name", "privmap"}, {"nodes", json::array({0})}}})},
            {"nodes", json::array()},
            {"meshes", json::array()},
            {"materials", json::array()},
            {"accessors", json::array()},
            {"bufferViews", json::array()}};
  }

  /// A material of a colour and opacity; equal ones are shared.
  int material(const Colour& c, double alpha, const std::string& name) {
    const std::string key = name + json(c).dump() + std::to_string(alpha);
    for (std::size_t i = 0; i < material_keys_.size(); ++i)
      if (material_keys_[i] == key) return static_cast<int>(i);
    json m = {{"name", name},
              {"doubleSided", true},
              {"pbrMetallicRoughness",
               {{"baseColorFactor", {c[0], c[1], c[2], alpha}},
                {"metallicFactor", 0.0},
                {"roughnessFactor", 0.9}}}};
    if (alpha < 1.0) m["alphaMode"] = "BLEND";
    doc_["materials"].push_back(std::move(m));
    material_keys_.push_back(key);
    return static_cast<int>(material_keys_.size() - 1);
  }

  int mesh(const std::string& name, const kernels::TriangleMesh& mesh, int material) {
    Eigen::Vector3f lo = Eigen::Vector3f::Constant(0), hi = lo;
    if (!mesh.vertices.empty()) lo = hi = mesh.vertices.front();
    std::vector<float> positions;
    for (const Eigen::Vector3f& v : mesh.vertices) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
      positions.insert(positions.end(), {v.x(), v.y(), v.z()});
    }
    std::vector<std::uint32_t> indices;
    for (const auto& t : mesh.triangles) indices.insert(indices.end(), t.begin(), t.end());
    const int pos =
        accessor(positions, "VEC3", kArrayBuffer,
                 json{{"min", {lo.x(), lo.y(), lo.z()}}, {"max", {hi.x(), hi.y(), hi.z()}}});
    const int idx = accessor(indices, "SCALAR", kElementArrayBuffer, json::object());
    doc_["meshes"].push_back({{"name", name},
                              {"primitives", json::array({json{{"attributes", {{"POSITION", pos}}},
                                                               {"indices", idx},
                                                               {"material", material}}})}});
    return static_cast<int>(doc_["meshes"].size() - 1);
  }

  /// A node; returns its index. `parent` -1: the root list is the scene's (only node 0).
  int node(json n, int parent) {
    json& nodes = doc_["nodes"];
    nodes.push_back(std::move(n));
    const int index = static_cast<int>(nodes.size() - 1);
    if (parent >= 0) nodes[parent]["children"].push_back(index);
    return index;
  }

  /// A tightly packed accessor of floats or unsigned ints in its own buffer view.
  template <class T>
  int accessor(const std::vector<T>& values, const char* type, int target, json extra) {
    static_assert(sizeof(T) == 4);
    const int components = std::string(type) == "SCALAR" ? 1 : std::string(type) == "VEC3" ? 3 : 4;
    json view = {
        {"buffer", 0}, {"byteOffset", bin_.size()}, {"byteLength", values.size() * sizeof(T)}};
    if (target) view["target"] = target;
    const std::size_t at = bin_.size();
    bin_.resize(at + values.size() * sizeof(T));
    if (!values.empty()) std::memcpy(bin_.data() + at, values.data(), values.size() * sizeof(T));
    doc_["bufferViews"].push_back(std::move(view));
    json a = {{"bufferView", doc_["bufferViews"].size() - 1},
              {"componentType", std::is_floating_point_v<T> ? kFloat : kUnsignedInt},
              {"count", values.size() / components},
              {"type", type}};
    a.update(extra);
    doc_["accessors"].push_back(std::move(a));
    return static_cast<int>(doc_["accessors"].size() - 1);
  }

  json& doc() { return doc_; }
  const std::string& bin() const { return bin_; }

 private:
  json doc_;
  std::string bin_;
  std::vector<std::string> material_keys_;
};

json translationOf(const Eigen::Isometry3d& t) {
  return {t.translation().x(), t.translation().y(), t.translation().z()};
}
json rotationOf(const Eigen::Isometry3d& t) {
  const Eigen::Quaterniond q(t.rotation());
  return {q.x(), q.y(), q.z(), q.w()};  // glTF's order
}
json trsNode(const std::string& name, const Eigen::Isometry3d& t) {
  return {{"name", name}, {"translation", translationOf(t)}, {"rotation", rotationOf(t)}};
}

/// A link's pose in its parent's frame, from world poses.
Eigen::Isometry3d localPose(const ViewScene& scene, const Eigen::Isometry3d* world, std::size_t l) {
  const std::int32_t p = scene.links[l].parent;
  return p < 0 ? world[l] : world[p].inverse() * world[l];
}

/// The link nodes (one per link, in link order) under `robot`.
std::vector<int> addRobot(GltfBuilder& b, const ViewScene& scene, int robot) {
  const int material = b.material({0.85f, 0.85f, 0.88f}, 1.0, "robot");
  std::vector<kernels::TriangleMesh> link_meshes(scene.links.size());
  for (const ViewSphere& s : scene.spheres)
    detail::append(link_meshes[s.link], detail::sphereMesh(s.center, s.radius, 8));
  std::vector<int> nodes(scene.links.size());
  for (std::size_t l = 0; l < scene.links.size(); ++l) {
    json n = trsNode(scene.links[l].name, localPose(scene, scene.rest_poses.data(), l));
    if (!link_meshes[l].triangles.empty())
      n["mesh"] = b.mesh(scene.links[l].name, link_meshes[l], material);
    const std::int32_t parent = scene.links[l].parent;
    nodes[l] = b.node(std::move(n), parent < 0 ? robot : nodes[parent]);
  }
  const Eigen::Isometry3d cone(scene.camera.in_link);
  json n = trsNode("camera_cone", cone);
  n["mesh"] = b.mesh("camera_cone", detail::sectorMesh(scene.camera.half_angle, scene.camera.range),
                     b.material(kConeColour, 0.35, "camera_cone"));
  b.node(std::move(n), nodes[scene.camera.link]);
  return nodes;
}

void addAnimation(GltfBuilder& b, const ViewScene& scene, const PathTrack& track,
                  const std::vector<int>& link_nodes, const std::vector<int>& seen_nodes) {
  std::vector<float> times(track.times.begin(), track.times.end());
  const int key_times =
      b.accessor(times, "SCALAR", 0, json{{"min", {times.front()}}, {"max", {times.back()}}});
  json samplers = json::array(), channels = json::array();
  const auto channel = [&](int input, int output, const char* interpolation, int node,
                           const char* path) {
    samplers.push_back({{"input", input}, {"output", output}, {"interpolation", interpolation}});
    channels.push_back(
        {{"sampler", samplers.size() - 1}, {"target", {{"node", node}, {"path", path}}}});
  };
  for (std::size_t l = 0; l < scene.links.size(); ++l) {
    std::vector<float> translation, rotation;
    for (std::size_t k = 0; k < track.times.size(); ++k) {
      const Eigen::Isometry3d local = localPose(scene, &track.link_poses[k * track.links], l);
      const Eigen::Vector3d t = local.translation();
      const Eigen::Quaterniond q(local.rotation());
      translation.insert(translation.end(), {float(t.x()), float(t.y()), float(t.z())});
      rotation.insert(rotation.end(), {float(q.x()), float(q.y()), float(q.z()), float(q.w())});
    }
    channel(key_times, b.accessor(translation, "VEC3", 0, json::object()), "LINEAR", link_nodes[l],
            "translation");
    channel(key_times, b.accessor(rotation, "VEC4", 0, json::object()), "LINEAR", link_nodes[l],
            "rotation");
  }
  // Seen tracks: a step per segment (its midpoint's answer), then the end state held.
  std::vector<float> step_times(track.times.begin(), track.times.end() - 1);
  if (step_times.empty()) step_times.push_back(0.0f);
  const int step_input = b.accessor(
      step_times, "SCALAR", 0, json{{"min", {step_times.front()}}, {"max", {step_times.back()}}});
  for (std::size_t r = 0; r < seen_nodes.size(); ++r) {
    std::vector<float> scale;
    for (std::size_t s = 0; s < step_times.size(); ++s) {
      bool seen = false;
      if (s < track.seen.size())
        for (const std::uint32_t x : track.seen[s]) seen |= x == r;
      const float v = seen ? 1.0f : 0.0f;
      scale.insert(scale.end(), {v, v, v});
    }
    channel(step_input, b.accessor(scale, "VEC3", 0, json::object()), "STEP", seen_nodes[r],
            "scale");
  }
  json intervals = json::object();
  const auto seen = seenIntervals(track, scene.regions.size());
  for (std::size_t r = 0; r < seen.size(); ++r) intervals[scene.regions[r].name] = seen[r];
  b.doc()["animations"].push_back({{"name", track.id},
                                   {"samplers", std::move(samplers)},
                                   {"channels", std::move(channels)},
                                   {"extras",
                                    {{"query", track.query},
                                     {"weight", track.weight},
                                     {"length", track.length},
                                     {"violation", track.violation},
                                     {"violation_fraction", track.violationFraction()},
                                     {"seen_intervals", std::move(intervals)}}}});
}

std::string base64(const std::string& bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const std::uint32_t v = (std::uint8_t(bytes[i]) << 16) | (std::uint8_t(bytes[i + 1]) << 8) |
                            std::uint8_t(bytes[i + 2]);
    for (int s = 18; s >= 0; s -= 6) out += kAlphabet[(v >> s) & 63];
  }
  if (i < bytes.size()) {
    std::uint32_t v = std::uint8_t(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= std::uint8_t(bytes[i + 1]) << 8;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

void putU32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out += static_cast<char>((v >> (8 * i)) & 0xff);
}

std::string glb(const std::string& json_text, const std::string& bin) {
  std::string j = json_text, b = bin;
  while (j.size() % 4) j += ' ';
  while (b.size() % 4) b += '\0';
  std::string out = "glTF";
  putU32(out, 2);
  putU32(out, static_cast<std::uint32_t>(12 + 8 + j.size() + 8 + b.size()));
  putU32(out, static_cast<std::uint32_t>(j.size()));
  out += "JSON";
  out += j;
  putU32(out, static_cast<std::uint32_t>(b.size()));
  out += "BIN";
  out += '\0';
  out += b;
  return out;
}

}  // namespace

std::string writeGltf(const ViewScene& scene, std::span<const PathTrack> paths,
                      GltfContainer container) {
  GltfBuilder b;
  // privmap's frame is z-up, glTF's y-up: the root turns z into y.
  const int root = b.node(
      {{"name", "privmap"}, {"rotation", {-0.7071067811865476, 0, 0, 0.7071067811865476}}}, -1);
  const int environment = b.node({{"name", "environment"}}, root);
  for (const ViewMesh& m : scene.meshes) {
    const bool human = m.kind == ViewMesh::Kind::Human;
    const int material = b.material(m.colour, 1.0, human ? "person:" + m.name : "obstacle");
    b.node({{"name", m.name}, {"mesh", b.mesh(m.name, m.mesh, material)}}, environment);
  }
  const int privacy = b.node({{"name", "privacy"}}, root);
  std::vector<int> seen_nodes;
  for (const ViewRegion& r : scene.regions) {
    const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
    const int region = b.node({{"name", r.name},
                               {"translation", {r.center.x(), r.center.y(), r.center.z()}},
                               {"mesh", b.mesh(r.name, detail::sphereMesh(zero, r.radius),
                                               b.material(r.colour, 0.25, "privacy:" + r.name))}},
                              privacy);
    seen_nodes.push_back(
        b.node({{"name", "seen:" + r.name},
                {"scale", {0, 0, 0}},
                {"mesh", b.mesh("seen:" + r.name, detail::sphereMesh(zero, 0.5 * r.radius),
                                b.material(r.colour, 1.0, "seen:" + r.name))}},
               region));
  }
  const int robot = b.node({{"name", "robot"}}, root);
  const std::vector<int> link_nodes = addRobot(b, scene, robot);
  for (const PathTrack& t : paths) addAnimation(b, scene, t, link_nodes, seen_nodes);

  json& doc = b.doc();
  json buffer = {{"byteLength", b.bin().size()}};
  if (container == GltfContainer::Text)
    buffer["uri"] = "data:application/octet-stream;base64," + base64(b.bin());
  doc["buffers"] = json::array({std::move(buffer)});
  if (container == GltfContainer::Text) return doc.dump(1) + "\n";
  return glb(doc.dump(), b.bin());
}

}  // namespace privmap::view
