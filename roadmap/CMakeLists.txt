# privmap::roadmap — robot model (URDF), planning groups, configuration validity; later PRM*.
add_library(privmap_roadmap
  src/yaml_input.cpp
  src/robot_model.cpp
  src/configuration_checker.cpp
  src/self_collision_sampling.cpp
)
add_library(privmap::roadmap ALIAS privmap_roadmap)
target_include_directories(privmap_roadmap PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_compile_features(privmap_roadmap PUBLIC cxx_std_20)
target_link_libraries(privmap_roadmap
  PUBLIC privmap::kernels Eigen3::Eigen
  PUBLIC yaml-cpp
  PRIVATE urdfdom::urdfdom_model console_bridge::console_bridge privmap_warnings)
