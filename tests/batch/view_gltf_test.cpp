// The viewer's tracks against the sweep that found the paths, and the glTF export read back by
// an independent parser (assimp's importer): its nodes, its animations' durations and its key
// poses against forward kinematics.

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <functional>

#include "privmap/cli/view_inputs.hpp"
#include "privmap/view/view_scene.hpp"
#include "view_fixture.hpp"

namespace privmap::test {
namespace {

namespace fs = std::filesystem;

batch::ViewInputs inputsOf(const SweptTiny& t) {
  batch::ViewInputs in;
  in.scene = t.scene;
  in.roadmap = t.roadmap;
  in.labels = t.labels;
  in.paths = t.sweep;
  return in;
}

TEST(ViewTrack, ReproducesTheSweepsLengthAndViolationOfEveryPath) {
  const SweptTiny t;
  batch::ViewInputs in = inputsOf(t);
  std::size_t checked = 0, violating = 0;
  for (const auto& row : t.runs()) {
    if (row.at("solved") != "1") continue;
    in.path_ids = {row.at("query") + ":" + row.at("weight")};
    const batch::LoadedView v = batch::loadView(in);
    ASSERT_EQ(v.tracks.size(), 1u);
    const view::PathTrack& track = v.tracks[0];
    // Cut and labelled as the edges were: the same lengths, summed in another order.
    EXPECT_NEAR(track.length, std::stod(row.at("length")), 1e-9) << in.path_ids[0];
    EXPECT_NEAR(track.violation, std::stod(row.at("violation")), 1e-9) << in.path_ids[0];
    EXPECT_NEAR(track.duration(), track.length, 1e-9);
    EXPECT_EQ(track.seen.size() + 1, track.times.size());
    violating += track.violation > 0.0;
    ++checked;
  }
  EXPECT_GE(checked, 6u);
  EXPECT_GE(violating, 1u) << "no path sees anybody: the test checks nothing about the seen track";
}

/// A node's transform as an isometry (assimp stores row-major 4x4 matrices).
Eigen::Isometry3d isometryOf(const aiMatrix4x4& m) {
  Eigen::Matrix4d e;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) e(r, c) = m[r][c];
  return Eigen::Isometry3d(e);
}

Eigen::Isometry3d isometryOf(const aiVector3D& t, const aiQuaternion& q) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized().toRotationMatrix();
  out.translation() = Eigen::Vector3d(t.x, t.y, t.z);
  return out;
}

const aiNode* findNode(const aiNode* node, const std::string& name) {
  if (name == node->mName.C_Str()) return node;
  for (unsigned i = 0; i < node->mNumChildren; ++i)
    if (const aiNode* found = findNode(node->mChildren[i], name)) return found;
  return nullptr;
}

std::size_t countNodes(const aiNode* node) {
  std::size_t n = 1;
  for (unsigned i = 0; i < node->mNumChildren; ++i) n += countNodes(node->mChildren[i]);
  return n;
}

/// A link's pose in the robot's frame at one key of an animation: its animated local
/// transforms chained up to the "robot" node.
Eigen::Isometry3d animatedPose(const aiAnimation& animation, const aiNode* node, unsigned key) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  for (; node && std::string(node->mName.C_Str()) != "robot"; node = node->mParent) {
    Eigen::Isometry3d local = isometryOf(node->mTransformation);
    for (unsigned c = 0; c < animation.mNumChannels; ++c) {
      const aiNodeAnim& ch = *animation.mChannels[c];
      if (ch.mNodeName == node->mName) {
        EXPECT_GT(ch.mNumPositionKeys, key);
        local = isometryOf(ch.mPositionKeys[key].mValue, ch.mRotationKeys[key].mValue);
      }
    }
    pose = local * pose;
  }
  return pose;
}

TEST(ViewGltf, ReadBackByAssimpWithTheTreeAnimationsAndKeyPosesOfForwardKinematics) {
  const SweptTiny t;
  const fs::path glb = t.dir / "tiny.glb";
  const CommandRun run =
      privmap("export " + t.inputs() + " --path 0 --format glb -o " + glb.string());
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_TRUE(run.out.empty());

  batch::ViewInputs in = inputsOf(t);
  in.path_ids = {"0"};
  const batch::LoadedView v = batch::loadView(in);
  ASSERT_GE(v.tracks.size(), 2u);

  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(glb.string(), 0);
  ASSERT_NE(scene, nullptr) << importer.GetErrorString();
  // privmap > environment (a node per mesh), privacy (a sphere and its "seen" child per
  // region), robot (a node per link), and the cone on the camera link.
  const std::size_t expected =
      1 + 1 + v.view.meshes.size() + 1 + 2 * v.view.regions.size() + 1 + v.view.links.size() + 1;
  EXPECT_EQ(countNodes(scene->mRootNode), expected);
  ASSERT_NE(findNode(scene->mRootNode, "camera_cone"), nullptr);
  EXPECT_EQ(findNode(scene->mRootNode, "camera_cone")->mParent->mName.C_Str(),
            v.view.links[v.view.camera.link].name);
  for (const view::ViewRegion& r : v.view.regions)
    EXPECT_NE(findNode(scene->mRootNode, "seen:" + r.name), nullptr) << r.name;

  ASSERT_EQ(scene->mNumAnimations, v.tracks.size());
  const roadmap::ConfigurationChecker checker = v.scene.checker(v.view.group);
  const std::vector<nlohmann::json> saved = t.paths();
  for (unsigned a = 0; a < scene->mNumAnimations; ++a) {
    const aiAnimation& animation = *scene->mAnimations[a];
    const view::PathTrack& track = v.tracks[a];
    EXPECT_EQ(std::string(animation.mName.C_Str()), track.id);
    const double ticks = animation.mTicksPerSecond > 0 ? animation.mTicksPerSecond : 1.0;
    EXPECT_NEAR(animation.mDuration / ticks, track.length, 1e-4) << track.id;
    // The first and last keys are the path's start and goal: FK there, link by link.
    std::vector<double> start, goal;
    for (const nlohmann::json& p : saved)
      if (p["query"] == track.query && p["weight"].get<double>() == track.weight) {
        start = p["configurations"].front().get<std::vector<double>>();
        goal = p["configurations"].back().get<std::vector<double>>();
      }
    ASSERT_FALSE(start.empty()) << track.id;
    const unsigned last = static_cast<unsigned>(track.times.size() - 1);
    for (const auto& [key, q] : {std::pair{0u, start}, std::pair{last, goal}}) {
      const std::vector<Eigen::Isometry3d> fk = view::linkPoses(checker, q);
      for (std::size_t l = 1; l < v.view.links.size(); ++l) {
        const aiNode* node = findNode(scene->mRootNode, v.view.links[l].name);
        ASSERT_NE(node, nullptr) << v.view.links[l].name;
        const Eigen::Isometry3d pose = animatedPose(animation, node, key);
        EXPECT_LT((pose.translation() - fk[l].translation()).norm(), 1e-5)
            << track.id << " key " << key << " link " << v.view.links[l].name;
        EXPECT_LT((pose.linear() - fk[l].linear()).norm(), 1e-5)
            << track.id << " key " << key << " link " << v.view.links[l].name;
      }
    }
  }

  // The text container holds the same document.
  const fs::path gltf = t.dir / "tiny.gltf";
  ASSERT_EQ(privmap("export " + t.inputs() + " --path 0 --format gltf -o " + gltf.string()).status,
            0);
  Assimp::Importer text_importer;
  const aiScene* text = text_importer.ReadFile(gltf.string(), 0);
  ASSERT_NE(text, nullptr) << text_importer.GetErrorString();
  EXPECT_EQ(countNodes(text->mRootNode), expected);
  EXPECT_EQ(text->mNumAnimations, scene->mNumAnimations);
}

TEST(ViewGltf, TheSameInputsGiveTheSameBytes) {
  const SweptTiny t;
  const fs::path a = t.dir / "a.glb", b = t.dir / "b.glb";
  ASSERT_EQ(privmap("export " + t.inputs() + " --format glb -o " + a.string()).status, 0);
  ASSERT_EQ(privmap("export " + t.inputs() + " --format glb -o " + b.string()).status, 0);
  EXPECT_EQ(readAll(a), readAll(b));
  EXPECT_EQ(readAll(a).substr(0, 4), "glTF");
}

}  // namespace
}  // namespace privmap::test
