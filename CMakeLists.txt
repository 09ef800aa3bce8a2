cmake_minimum_required(VERSION 3.22)
project(privmap VERSION 0.1.0 LANGUAGES CXX)

# No global flags: every target states its own standard and warnings (see STYLE.md).
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PRIVMAP_BUILD_TESTS "Build the GoogleTest suites" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(assimp REQUIRED)
find_package(urdfdom REQUIRED)
find_package(console_bridge REQUIRED)  # urdfdom reports parse errors through it
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(ompl REQUIRED)

# Where shipped data (robots, human mesh, scenes) lives; a user may override with the
# PRIVMAP_DATA_DIR environment variable at run time.
set(PRIVMAP_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/scenes" CACHE PATH "Shipped scene data")

add_library(privmap_warnings INTERFACE)
target_compile_options(privmap_warnings INTERFACE -Wall -Wextra -Wpedantic -Wno-unused-parameter)

# One library per folder: privmap_<name> with the alias privmap::<name>, its include/ folder
# public, C++20, warnings private.
function(privmap_add_library name)
  add_library(privmap_${name} ${ARGN})
  add_library(privmap::${name} ALIAS privmap_${name})
  target_include_directories(privmap_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
  target_compile_features(privmap_${name} PUBLIC cxx_std_20)
  target_link_libraries(privmap_${name} PRIVATE privmap_warnings)
endfunction()

add_subdirectory(kernels)
add_subdirectory(roadmap)
add_subdirectory(scenes)
add_subdirectory(batch)

if(PRIVMAP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
