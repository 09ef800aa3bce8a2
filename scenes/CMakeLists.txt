# privmap::scenes — scene YAML, meshes via assimp, humans, crowds, the collision world, and a
# scene loaded for work (LoadedScene) with the roadmap files that belong to it.
privmap_add_library(scenes
  src/scene_loader.cpp
  src/scene_cameras.cpp
  src/mesh_loader.cpp
  src/crowd.cpp
  src/world_builder.cpp
  src/occluders.cpp
  src/data_dir.cpp
  src/scene_hash.cpp
  src/loaded_scene.cpp
)
target_compile_definitions(privmap_scenes PRIVATE PRIVMAP_DATA_DIR="${PRIVMAP_DATA_DIR}")
target_link_libraries(privmap_scenes
  PUBLIC privmap::roadmap privmap::kernels privmap::foundation
  PRIVATE assimp::assimp yaml-cpp)
