#pragma once
// A scene and its paths as one glTF 2.0 file (https://www.khronos.org/gltf/), which Blender,
// three.js and every glTF viewer open:
//  - node "privmap" (the only root) holds "environment" (a node per obstacle and person mesh),
//    "privacy" (a translucent sphere per privacy region in its person's colour, each with a
//    child "seen:<region>", a brighter sphere scaled to 0 while nobody sees the region) and the
//    robot: a node per link of its kinematic tree named after the link, parented as in the
//    URDF, with its collision spheres as its mesh, at the scene's rest configuration;
//  - the camera link's node has a child "camera_cone", the camera's spherical sector (pink);
//  - each path is an animation named after it: translation and rotation of every link node
//    (LINEAR, keys at the track's segment ends, time = arc length) and the scale of each
//    "seen:<region>" node (STEP: 1 while the camera sees the region), so a viewer playing it
//    shows who is in view when; the animation's `extras` carry the query, weight, length,
//    violating length and the seen intervals per region.
// The bytes depend only on the inputs.

#include <span>
#include <string>

#include "privmap/view/path_track.hpp"
#include "privmap/view/view_scene.hpp"

namespace privmap::view {

enum class GltfContainer : std::uint8_t {
  Binary,  ///< .glb: the JSON and one binary buffer in one file
  Text,    ///< .gltf: JSON with the buffer embedded as a base64 data URI
};

/// The whole file's bytes.
std::string writeGltf(const ViewScene& scene, std::span<const PathTrack> paths,
                      GltfContainer container);

}  // namespace privmap::view
