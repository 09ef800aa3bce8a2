# privmap::kernels — hot, data-parallel inner loops on flat data. No file I/O, no OMPL.
privmap_add_library(kernels
  src/kinematic_tree.cpp
  src/collision_primitives.cpp
  src/collision_world.cpp
  src/robot_spheres.cpp
  src/embree_device.cpp
  src/triangle_scene.cpp
  src/embree_mesh.cpp
  src/cone.cpp
  src/ray_bundle.cpp
  src/occluder_scene.cpp
  src/visibility.cpp
)
target_link_libraries(privmap_kernels
  PUBLIC Eigen3::Eigen
  PRIVATE embree)

# visibility.cpp's tile loop must vectorise: no errno from sqrt, and comparisons that may be
# evaluated unconditionally (neither changes a result). The ray-sphere entry is evaluated in the
# tile loop, in the second stage and in the exhaustive reference, which must agree bit for bit:
# no contraction into FMAs that one loop may get and another not.
set_source_files_properties(src/visibility.cpp PROPERTIES
  COMPILE_OPTIONS "-ffp-contract=off;-fno-math-errno;-fno-trapping-math")
