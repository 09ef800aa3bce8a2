# The privmap examples: a project of its own that uses an installed privmap, as any program
# outside this repository would. Nothing here points into privmap's source or build tree.
#
#   cmake --install build --prefix /tmp/privmap              # in privmap's checkout
#   cmake -S docs/examples -B /tmp/examples -G Ninja -DCMAKE_PREFIX_PATH=/tmp/privmap
#   cmake --build /tmp/examples
cmake_minimum_required(VERSION 3.22)
project(privmap_examples LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Finds privmap's libraries and, through its config, the libraries they need (OMPL, Embree,
# TBB, ...). The targets carry their include folders and C++20.
find_package(privmap 0.1 REQUIRED)

# Label a roadmap and sweep privacy weights: privmap::sweep brings labels, scenes, roadmap.
add_executable(label_and_sweep label_and_sweep.cpp)
target_link_libraries(label_and_sweep PRIVATE privmap::sweep)

# Plan with an OMPL planner on privmap's collision checking: privmap::roadmap holds the OMPL
# adapters and links OMPL (privmap::ompl), privmap::scenes loads the scene.
add_executable(plan_with_ompl plan_with_ompl.cpp)
target_link_libraries(plan_with_ompl PRIVATE privmap::scenes privmap::roadmap)

# Plan with an OMPL planner that optimizes the privacy cost: privmap::labels holds the
# objective (PrivacyObjective) and the labeller, and brings scenes, roadmap and OMPL.
add_executable(plan_privately_with_ompl plan_privately_with_ompl.cpp)
target_link_libraries(plan_privately_with_ompl PRIVATE privmap::labels)
