# The boilerplate every privmap library shares.

# Our warning flags, for our own code only (the tests and the executable link this target).
# The libraries take the flags as private compile options rather than linking the target: a
# static library's PRIVATE links appear in its exported interface ($<LINK_ONLY:…>), and the
# installed package would have to carry privmap_warnings for nothing.
add_library(privmap_warnings INTERFACE)
target_compile_options(privmap_warnings INTERFACE -Wall -Wextra -Wpedantic -Wno-unused-parameter)

# privmap_add_library(<name> [PRIVATE_TARGET] <sources...>): the library privmap_<name> with the
# alias privmap::<name>, its folder's include/ public (installed under include/), C++20,
# warnings private. PRIVATE_TARGET marks a target for the executable and the tests only (cli,
# bench): it is never installed, so no library user can link it.
set(PRIVMAP_INSTALLED_TARGETS "" CACHE INTERNAL "")
function(privmap_add_library name)
  set(sources ${ARGN})
  set(installed TRUE)
  if(sources AND "${ARGV1}" STREQUAL "PRIVATE_TARGET")
    list(REMOVE_AT sources 0)
    set(installed FALSE)
  endif()
  add_library(privmap_${name} ${sources})
  add_library(privmap::${name} ALIAS privmap_${name})
  set_target_properties(privmap_${name} PROPERTIES EXPORT_NAME ${name}
                                                   POSITION_INDEPENDENT_CODE ON)
  target_include_directories(privmap_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(privmap_${name} PUBLIC cxx_std_20)
  target_compile_options(privmap_${name} PRIVATE
    $<TARGET_PROPERTY:privmap_warnings,INTERFACE_COMPILE_OPTIONS>)
  if(installed)
    set(PRIVMAP_INSTALLED_TARGETS ${PRIVMAP_INSTALLED_TARGETS} privmap_${name}
        CACHE INTERNAL "")
    # include/privmap/<name>/*.hpp, installed as <prefix>/include/privmap/<name>/*.hpp.
    install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
            FILES_MATCHING PATTERN "*.hpp")
  endif()
endfunction()
