# privmap's third-party dependencies, all from Debian packages (scripts/setup installs them).
# Shared between the build and the installed package's privmapConfig.cmake, so a consumer
# finds exactly what privmap was built against.
include(CMakeFindDependencyMacro)
macro(privmap_find_dependencies find)
  cmake_language(CALL ${find} Eigen3 3.3 REQUIRED NO_MODULE)
  cmake_language(CALL ${find} embree 3 REQUIRED)
  cmake_language(CALL ${find} TBB REQUIRED)
  cmake_language(CALL ${find} assimp REQUIRED)
  cmake_language(CALL ${find} urdfdom REQUIRED)
  cmake_language(CALL ${find} console_bridge REQUIRED)  # urdfdom reports parse errors through it
  cmake_language(CALL ${find} yaml-cpp REQUIRED)
  cmake_language(CALL ${find} nlohmann_json 3 REQUIRED)
  cmake_language(CALL ${find} ompl REQUIRED)
endmacro()

if(PRIVMAP_FINDING_INSTALLED_PACKAGE)
  privmap_find_dependencies(find_dependency)
else()
  privmap_find_dependencies(find_package)
  find_package(CLI11 REQUIRED)  # the command line only
endif()

# OMPL's config exports variables, not a target: privmap::ompl wraps them. Only OMPL's own
# include folder is added: its list also carries /usr/include, which as a -isystem path breaks
# libstdc++'s #include_next. Only libompl itself is linked: the rest of OMPL_LIBRARIES (boost
# serialization, ODE) are its own shared dependencies, whose -dev symlinks Debian's libompl-dev
# does not pull in.
if(NOT TARGET privmap::ompl)
  find_library(PRIVMAP_OMPL_LIBRARY NAMES ompl PATHS ${OMPL_LIBRARY_DIRS} REQUIRED)
  add_library(privmap::ompl INTERFACE IMPORTED)
  set_target_properties(privmap::ompl PROPERTIES
    INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIR}"
    INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${PRIVMAP_OMPL_LIBRARY}")
endif()
