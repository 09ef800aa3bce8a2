# privmap::batch — orchestration and the privmap command line.
add_library(privmap_batch
  src/config_csv.cpp
  src/loaded_scene.cpp
  src/allowed_collisions_io.cpp
  src/atomic_file.cpp
  src/inspect.cpp
  src/bench.cpp
  src/json_output.cpp
  src/progress.cpp
  src/roadmap_io.cpp
  src/roadmap_command.cpp
  src/bench_roadmap.cpp
  src/inspect_visibility.cpp
  src/bench_visibility.cpp
)
add_library(privmap::batch ALIAS privmap_batch)
target_include_directories(privmap_batch PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_compile_features(privmap_batch PUBLIC cxx_std_20)
target_link_libraries(privmap_batch
  PUBLIC privmap::scenes privmap::roadmap privmap::kernels
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE TBB::tbb privmap_warnings)

add_executable(privmap src/main.cpp)
target_link_libraries(privmap PRIVATE privmap::batch CLI11::CLI11 privmap_warnings)
# build/privmap, where the README's commands expect it.
set_target_properties(privmap PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
