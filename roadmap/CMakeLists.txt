# privmap::roadmap — robot model (URDF), planning groups, configuration validity, PRM*
# roadmaps (OMPL and a parallel builder), the CSR roadmap graph and its file, graph search.
privmap_add_library(roadmap
  src/robot_model.cpp
  src/configuration_checker.cpp
  src/self_collision_sampling.cpp
  src/state_space.cpp
  src/motion_validation.cpp
  src/nearest_neighbors.cpp
  src/roadmap_graph.cpp
  src/roadmap_settings.cpp
  src/roadmap_file.cpp
  src/ompl_adapters.cpp
  src/roadmap_builder.cpp
  src/roadmap_queries.cpp
  src/graph_search.cpp
  src/bidirectional_search.cpp
)
# nanoflann (libnanoflann-dev) is header-only, in /usr/include.
find_path(PRIVMAP_NANOFLANN_INCLUDE_DIR nanoflann.hpp REQUIRED)
target_link_libraries(privmap_roadmap
  PUBLIC privmap::foundation privmap::kernels privmap::ompl Eigen3::Eigen TBB::tbb
  PRIVATE urdfdom::urdfdom_model console_bridge::console_bridge)
