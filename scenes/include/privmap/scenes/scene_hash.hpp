#pragma once
// The content hash of everything in a scene that decides whether a configuration of a group
// is valid: a roadmap records it and later stages refuse a roadmap whose hash differs.
//
// Covered: the robot description, URDF and allowed-collision file bytes; the group's name
// and bounds; the fixed configuration; the floor flag; every obstacle's shape, pose, sizes,
// scale and mesh file bytes; every human's mesh file bytes, pose and scale. Not covered (they
// change what the camera sees, not what collides): the camera, privacy regions, names.

#include <string>

#include "privmap/foundation/content_hash.hpp"
#include "privmap/kernels/visibility.hpp"
#include "privmap/scenes/scene.hpp"

namespace privmap::scenes {

/// Throws InputError when the scene does not set up `group`, or when a file it names cannot
/// be read.
ContentHash validityHash(const Scene& scene, const std::string& group);

/// The content hash of everything that decides what the camera sees with these settings: a
/// label file records it, and a sweep refuses labels whose hash differs from the scene's.
///
/// Covered: the model, the bundle size (rays), whether occlusion is on; the camera's field of
/// view and range; every privacy region's centre and radius; with occlusion on (rays), the
/// solid geometry as validityHash covers it (floor, obstacles, humans). Not covered: the ray
/// tracing mode (every mode gives the same answers), names, the robot (the roadmap's own hash
/// covers it).
///
/// `cameras` (names, as Scene::labelCameras takes them; empty: the group's own camera): with
/// any other list, each camera's name, link, axis, field of view and range are covered too.
ContentHash visibilityHash(const Scene& scene, const kernels::VisibilitySettings& settings,
                           std::span<const SceneCamera> cameras = {});

}  // namespace privmap::scenes
