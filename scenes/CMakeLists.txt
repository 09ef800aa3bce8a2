# privmap::scenes — scene YAML, meshes via assimp, humans, crowds, the collision world.
add_library(privmap_scenes
  src/scene_loader.cpp
  src/mesh_loader.cpp
  src/crowd.cpp
  src/world_builder.cpp
  src/occluders.cpp
  src/data_dir.cpp
  src/scene_hash.cpp
)
add_library(privmap::scenes ALIAS privmap_scenes)
target_include_directories(privmap_scenes PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_compile_features(privmap_scenes PUBLIC cxx_std_20)
target_compile_definitions(privmap_scenes PRIVATE PRIVMAP_DATA_DIR="${PRIVMAP_DATA_DIR}")
target_link_libraries(privmap_scenes
  PUBLIC privmap::roadmap privmap::kernels
  PRIVATE assimp::assimp yaml-cpp privmap_warnings)
