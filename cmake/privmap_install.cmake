# The installable package: headers, libraries and privmapConfig.cmake with privmap:: targets,
# so a consumer writes find_package(privmap) and links privmap::labels, privmap::sweep, …
# (docs/examples is such a consumer; tests/package/consumer_test.cmake builds it against a
# fresh install).
#
#   <prefix>/bin/privmap                                  the command line
#   <prefix>/include/privmap/<target>/*.hpp               public headers of each library
#   <prefix>/lib/<arch>/libprivmap_<target>.a             the libraries (static)
#   <prefix>/lib/<arch>/cmake/privmap/                    privmapConfig.cmake and the targets
#   <prefix>/share/privmap/                               the shipped data (scenes, robot, human)
#
# privmap_bench and privmap_cli (PRIVATE_TARGET) are not installed.
include(CMakePackageConfigHelpers)

install(TARGETS ${PRIVMAP_INSTALLED_TARGETS}
  EXPORT privmapTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})  # include/: each target's INSTALL_INTERFACE
install(TARGETS privmap RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The shipped data, as laid out in scenes/ (the scene files name robots/fetch.yaml relative to
# themselves). The libraries' built-in data folder stays PRIVMAP_DATA_DIR (the source tree's
# scenes/ by default): one library binary serves the build tree and the install, so it cannot
# know the prefix. A consumer that should not depend on the source tree sets the environment
# variable PRIVMAP_DATA_DIR to ${privmap_DATA_DIR} (set by privmapConfig.cmake), or configures
# privmap with -DPRIVMAP_DATA_DIR=<prefix>/share/privmap before building it.
set(PRIVMAP_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/privmap)
install(DIRECTORY scenes/robots scenes/assets DESTINATION ${PRIVMAP_INSTALL_DATADIR})
file(GLOB PRIVMAP_SHIPPED_SCENES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/*.yaml)
install(FILES ${PRIVMAP_SHIPPED_SCENES} DESTINATION ${PRIVMAP_INSTALL_DATADIR})

set(PRIVMAP_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/privmap)
install(EXPORT privmapTargets NAMESPACE privmap:: DESTINATION ${PRIVMAP_CMAKE_DIR})
configure_package_config_file(cmake/privmapConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/privmapConfig.cmake INSTALL_DESTINATION ${PRIVMAP_CMAKE_DIR}
  PATH_VARS PRIVMAP_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/privmapConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/privmapConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/privmapConfigVersion.cmake
              cmake/privmap_dependencies.cmake
        DESTINATION ${PRIVMAP_CMAKE_DIR})
