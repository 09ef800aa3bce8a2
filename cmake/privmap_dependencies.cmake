# privmap's third-party dependencies, all from Debian packages (scripts/setup installs them).
# Shared between the build and the installed package's privmapConfig.cmake, so a consumer
# finds exactly what privmap was built against.
#
# The libraries are static, so a consumer links their PRIVATE dependencies too (embree,
# assimp, urdfdom, console_bridge, yaml-cpp, TBB, xxHash): the installed package re-finds every
# one of them, not only those the public headers include.
include(CMakeFindDependencyMacro)

# `required` is REQUIRED in the build and empty for a consumer: find_dependency passes on the
# consumer's own REQUIRED / QUIET, and on a miss says which dependency is missing and returns
# from this file (privmapConfig.cmake then stops with privmap_FOUND false).
macro(privmap_find_dependencies find required)
  cmake_language(CALL ${find} Eigen3 3.3 ${required} NO_MODULE)
  cmake_language(CALL ${find} embree 3 ${required})
  cmake_language(CALL ${find} TBB ${required})
  cmake_language(CALL ${find} assimp ${required})
  cmake_language(CALL ${find} urdfdom ${required})
  cmake_language(CALL ${find} console_bridge ${required})  # urdfdom reports parse errors through it
  cmake_language(CALL ${find} yaml-cpp ${required})
  cmake_language(CALL ${find} nlohmann_json 3 ${required})
  cmake_language(CALL ${find} ompl ${required})
endmacro()

if(PRIVMAP_FINDING_INSTALLED_PACKAGE)
  privmap_find_dependencies(find_dependency "")
else()
  privmap_find_dependencies(find_package REQUIRED)
  find_package(CLI11 REQUIRED)  # the command line only
endif()

# OMPL's config exports variables, not a target: privmap::ompl wraps them. Only OMPL's own
# include folder is added: its list also carries /usr/include, which as a -isystem path breaks
# libstdc++'s #include_next. Only libompl itself is linked: the rest of OMPL_LIBRARIES (boost
# serialization, ODE) are its own shared dependencies, whose -dev symlinks Debian's libompl-dev
# does not pull in. The installed privmap_roadmap names privmap::ompl in its interface, so
# privmapConfig.cmake makes it again here, from the consumer's own find_dependency(ompl).
if(NOT TARGET privmap::ompl)
  find_library(PRIVMAP_OMPL_LIBRARY NAMES ompl PATHS ${OMPL_LIBRARY_DIRS} REQUIRED)
  add_library(privmap::ompl INTERFACE IMPORTED)
  set_target_properties(privmap::ompl PROPERTIES
    INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIR}"
    INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${PRIVMAP_OMPL_LIBRARY}")
endif()

# xxHash (libxxhash-dev) lives in /usr/include and has no CMake config: privmap::xxhash is
# the library found on this machine, so the installed privmap_foundation names a target, not
# the absolute path of the builder's libxxhash.so.
if(NOT TARGET privmap::xxhash)
  find_path(PRIVMAP_XXHASH_INCLUDE_DIR xxhash.h)
  find_library(PRIVMAP_XXHASH_LIBRARY xxhash)
  if(NOT PRIVMAP_XXHASH_INCLUDE_DIR OR NOT PRIVMAP_XXHASH_LIBRARY)
    if(PRIVMAP_FINDING_INSTALLED_PACKAGE)
      set(privmap_NOT_FOUND_MESSAGE
          "privmap could not be found because dependency xxHash (libxxhash-dev) could not be found.")
      set(privmap_FOUND False)
      return()
    endif()
    message(FATAL_ERROR "xxHash not found: install libxxhash-dev (scripts/setup does)")
  endif()
  add_library(privmap::xxhash UNKNOWN IMPORTED)
  # The header is in /usr/include, which every compiler searches: no include folder is added
  # (as a -isystem path it would break libstdc++'s #include_next, as for OMPL above).
  set_target_properties(privmap::xxhash PROPERTIES IMPORTED_LOCATION "${PRIVMAP_XXHASH_LIBRARY}")
endif()
