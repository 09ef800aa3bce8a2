# privmap::batch — orchestration and the privmap command line.
privmap_add_library(batch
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
  src/edge_labeller.cpp
  src/label_file.cpp
  src/label_command.cpp
  src/ompl_privacy_baseline.cpp
  src/bench_label.cpp
  src/bench_sweep.cpp
  src/sweep_queries.cpp
  src/sweep.cpp
  src/sweep_outputs.cpp
  src/sweep_command.cpp
  src/statistics.cpp
  src/output_folder.cpp
  src/run_manifest.cpp
  src/experiment.cpp
  src/python_scripts.cpp
  src/run_report.cpp
  src/run_jobs.cpp
  src/run_command.cpp
  src/crowd_instance.cpp
  src/crowd_study.cpp
  src/bench_crowds.cpp
)
# The git revision, for the manifests outputs carry: regenerated on every build (the file only
# changes, and recompiles, when the revision does).
set(PRIVMAP_REVISION_SOURCE "${CMAKE_CURRENT_BINARY_DIR}/generated/git_revision.cpp")
add_custom_target(privmap_git_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUTPUT=${PRIVMAP_REVISION_SOURCE}
          -P ${CMAKE_SOURCE_DIR}/cmake/git_revision.cmake
  BYPRODUCTS ${PRIVMAP_REVISION_SOURCE}
  COMMENT "Recording the git revision")
target_sources(privmap_batch PRIVATE ${PRIVMAP_REVISION_SOURCE})
# Where `privmap run` finds the plot scripts (PRIVMAP_SCRIPTS_DIR overrides it at run time).
set_property(SOURCE src/python_scripts.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             PRIVMAP_SCRIPTS_DIR="${CMAKE_SOURCE_DIR}/scripts")
add_dependencies(privmap_batch privmap_git_revision)

target_link_libraries(privmap_batch
  PUBLIC privmap::scenes privmap::roadmap privmap::kernels
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE TBB::tbb)

add_executable(privmap src/main.cpp)
target_link_libraries(privmap PRIVATE privmap::batch CLI11::CLI11 privmap_warnings)
# build/privmap, where the README's commands expect it.
set_target_properties(privmap PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
