# privmap::view — seeing what the camera sees: a scene, its robot and paths as a glTF 2.0 file,
# as a static three.js page (the assets in assets/, three.js from Debian's libjs-three), and as
# still pictures of that page from headless Chromium.
privmap_add_library(view
  src/tessellation.cpp
  src/view_scene.cpp
  src/path_track.cpp
  src/gltf_writer.cpp
  src/viewer_page.cpp
  src/sweep_paths.cpp
  src/headless_renderer.cpp
)
# Where viewerPage finds the page's own files (PRIVMAP_VIEW_ASSETS_DIR overrides it at run time).
set_property(SOURCE src/viewer_page.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             PRIVMAP_VIEW_ASSETS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/assets")
target_link_libraries(privmap_view PUBLIC privmap::sweep privmap::labels privmap::scenes)
