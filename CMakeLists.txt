cmake_minimum_required(VERSION 3.22)
project(privmap VERSION 0.1.0 LANGUAGES CXX)

# No global flags: every target states its own standard and warnings. A parent project that
# adds privmap with add_subdirectory keeps its own build type and does not build our tests.
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PRIVMAP_BUILD_TESTS "Build the GoogleTest suites" ${PROJECT_IS_TOP_LEVEL})

include(GNUInstallDirs)
include(cmake/privmap_dependencies.cmake)

# Where shipped data (robots, human mesh, scenes) lives; a user may override with the
# PRIVMAP_DATA_DIR environment variable at run time.
set(PRIVMAP_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/scenes" CACHE PATH "Shipped scene data")

include(cmake/privmap_targets.cmake)
include(cmake/privmap_sanitizers.cmake)  # PRIVMAP_SANITIZE, PRIVMAP_FUZZ (off by default)

# The layers, lowest first (docs/architecture.md): each folder is one target that sees only
# the include/ folders of the targets it links.
add_subdirectory(kernels/foundation)  # privmap::foundation: errors, hashing, files, YAML, threads
add_subdirectory(kernels)             # privmap::kernels: FK, collision and visibility loops
add_subdirectory(roadmap)             # privmap::roadmap: robot, validity, PRM*, graph search
add_subdirectory(scenes)              # privmap::scenes: scene files, meshes, crowds, worlds
add_subdirectory(batch)               # labels … planners, experiment; bench, cli

include(cmake/privmap_layers.cmake)
privmap_check_layers(foundation stats kernels roadmap scenes labels sweep fronts sensors audit
                     crowds planners view experiment workflow bench cli python)

include(cmake/privmap_install.cmake)

if(PRIVMAP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
