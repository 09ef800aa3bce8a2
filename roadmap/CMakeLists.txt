# privmap::roadmap — robot model (URDF), planning groups, configuration validity, PRM*
# roadmaps (OMPL and a parallel builder), the CSR roadmap graph and its file.
privmap_add_library(roadmap
  src/yaml_input.cpp
  src/robot_model.cpp
  src/configuration_checker.cpp
  src/self_collision_sampling.cpp
  src/content_hash.cpp
  src/binary_io.cpp
  src/state_space.cpp
  src/motion_validation.cpp
  src/nearest_neighbors.cpp
  src/roadmap_graph.cpp
  src/roadmap_settings.cpp
  src/roadmap_file.cpp
  src/ompl_adapters.cpp
  src/roadmap_builder.cpp
  src/roadmap_queries.cpp
  src/privacy_cost.cpp
  src/graph_search.cpp
)
target_link_libraries(privmap_roadmap
  PUBLIC privmap::kernels Eigen3::Eigen
  PUBLIC yaml-cpp
  PRIVATE urdfdom::urdfdom_model console_bridge::console_bridge)

# OMPL's config exports variables, not a target. Only its own include folder is added: its
# list also carries /usr/include, which as a -isystem path breaks libstdc++'s #include_next.
# xxHash (libxxhash-dev) and the header-only nanoflann (libnanoflann-dev) live in /usr/include.
find_path(PRIVMAP_XXHASH_INCLUDE_DIR xxhash.h REQUIRED)
find_library(PRIVMAP_XXHASH_LIBRARY xxhash REQUIRED)
find_path(PRIVMAP_NANOFLANN_INCLUDE_DIR nanoflann.hpp REQUIRED)
# Only libompl itself is linked: the rest of OMPL_LIBRARIES (boost serialization, ODE) are
# its own shared dependencies, and Debian's libompl-dev does not pull in their -dev symlinks.
find_library(PRIVMAP_OMPL_LIBRARY NAMES ompl PATHS ${OMPL_LIBRARY_DIRS} REQUIRED)
target_include_directories(privmap_roadmap SYSTEM PUBLIC ${OMPL_INCLUDE_DIR})
target_link_libraries(privmap_roadmap
  PUBLIC ${PRIVMAP_OMPL_LIBRARY} TBB::tbb
  PRIVATE ${PRIVMAP_XXHASH_LIBRARY})
