# privmap::experiment — `privmap run`: the experiment file, stages cached by the hashes of
# their inputs, the runner, the folders and manifests results are written in, the report.
privmap_add_library(experiment
  src/experiment.cpp
  src/study_fronts.cpp
  src/study_planners.cpp
  src/run_manifest.cpp
  src/python_scripts.cpp
  src/stage_inputs.cpp
  src/sweep_folder.cpp
  src/front_folder.cpp
  src/crowd_study_folder.cpp
  src/run_report.cpp
  src/report_numbers.cpp
  src/paper_claims.cpp
  src/study_comparison.cpp
  src/run_comparisons.cpp
  src/front_report.cpp
  src/planner_report.cpp
  src/run_jobs.cpp
  src/run_stages.cpp
  src/run_replicates.cpp
  src/replicate_runs.cpp
  src/run_fronts.cpp
  src/run_sensors.cpp
  src/sensor_report.cpp
  src/run_planners.cpp
  src/run_pictures.cpp
  src/run_record.cpp
  src/run_command.cpp
  src/run_stage.cpp
)
# The git revision, for the manifests outputs carry: regenerated on every build (the file only
# changes, and recompiles, when the revision does).
set(PRIVMAP_REVISION_SOURCE "${CMAKE_CURRENT_BINARY_DIR}/generated/git_revision.cpp")
add_custom_target(privmap_git_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${PRIVMAP_REVISION_SOURCE}
          -P ${PROJECT_SOURCE_DIR}/cmake/git_revision.cmake
  BYPRODUCTS ${PRIVMAP_REVISION_SOURCE}
  COMMENT "Recording the git revision")
target_sources(privmap_experiment PRIVATE ${PRIVMAP_REVISION_SOURCE})
add_dependencies(privmap_experiment privmap_git_revision)
# Where `privmap run` finds the plot scripts (PRIVMAP_SCRIPTS_DIR overrides it at run time).
set_property(SOURCE src/python_scripts.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             PRIVMAP_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts")
target_link_libraries(privmap_experiment
  PUBLIC privmap::crowds privmap::planners privmap::view privmap::fronts privmap::sensors privmap::sweep privmap::labels
  PRIVATE TBB::tbb)
