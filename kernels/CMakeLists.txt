# privmap::kernels — hot, data-parallel inner loops on flat data. No file I/O, no OMPL.
add_library(privmap_kernels
  src/kinematic_tree.cpp
  src/collision_primitives.cpp
  src/collision_world.cpp
  src/robot_spheres.cpp
  src/embree_device.cpp
  src/triangle_scene.cpp
)
add_library(privmap::kernels ALIAS privmap_kernels)
target_include_directories(privmap_kernels PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_compile_features(privmap_kernels PUBLIC cxx_std_20)
target_link_libraries(privmap_kernels
  PUBLIC Eigen3::Eigen
  PRIVATE embree privmap_warnings)
