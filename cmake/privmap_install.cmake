# The installable package: headers, libraries and privmapConfig.cmake with privmap:: targets,
# so a consumer writes find_package(privmap) and links privmap::labels, privmap::sweep, …
include(CMakePackageConfigHelpers)

install(TARGETS ${PRIVMAP_INSTALLED_TARGETS} privmap_warnings
  EXPORT privmapTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS privmap RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

set(PRIVMAP_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/privmap)
install(EXPORT privmapTargets NAMESPACE privmap:: DESTINATION ${PRIVMAP_CMAKE_DIR})
configure_package_config_file(cmake/privmapConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/privmapConfig.cmake INSTALL_DESTINATION ${PRIVMAP_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/privmapConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/privmapConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/privmapConfigVersion.cmake
              cmake/privmap_dependencies.cmake
        DESTINATION ${PRIVMAP_CMAKE_DIR})
