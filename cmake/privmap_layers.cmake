# The layering as a configure-time check: privmap_check_layers(<lowest> … <highest>) fails the
# configuration when a target links a privmap target that comes later in the list (a lower
# layer that reaches up), so a CMake edit cannot quietly undo what docs/architecture.md says.
# A layer whose target is not built (python with PRIVMAP_BUILD_PYTHON off) is skipped.
function(privmap_check_layers)
  set(layers ${ARGN})
  foreach(name IN LISTS layers)
    if(NOT TARGET privmap_${name})
      continue()
    endif()
    list(FIND layers ${name} level)
    get_target_property(links privmap_${name} LINK_LIBRARIES)
    foreach(link IN LISTS links)
      string(REGEX REPLACE "^(privmap::|privmap_)" "" linked "${link}")
      list(FIND layers "${linked}" linked_level)
      if(linked_level GREATER level)
        message(FATAL_ERROR "privmap_${name} links ${link}, a higher layer (docs/architecture.md)")
      endif()
    endforeach()
  endforeach()
endfunction()
