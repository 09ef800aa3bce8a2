find_package(GTest REQUIRED)
include(GoogleTest)

# Tests that read ../shared (reference data) skip themselves when it is absent.
get_filename_component(PRIVMAP_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" ABSOLUTE)

# Under the sanitizers (PRIVMAP_SANITIZE) every test runs except these, which run only in the
# plain build: the benchmarks, whose speed ratios mean nothing under ASan, and the whole-
# experiment runs, which repeat stages the unit tests already check under the sanitizers, at
# 10 to 20 times their Release time (about 7 minutes more on 2 cores; the run with pictures
# also starts a browser twice), and the planner studies on shipped scenes, which repeat the tiny
# scene's planner checks in OMPL's uninstrumented high-dimensional code (about 15 s each
# instead of 1). docs/testing.md.
set(PRIVMAP_RELEASE_ONLY_TESTS
  Scenes/ShippedPlanners.*
  Cli.QuickBenchReportsFkAndCollisionRates
  BenchVisibility.*
  RunKill.*
  RunCommand.MiniatureExperimentEndToEndWithItsCache
  RunCommand.CrowdStudyEndToEndWithItsCacheAndFigure
  RunCommand.AnInterruptedRunResumesIntoItsFolderWithTheSameResults
  RunReplicates.EveryReplicateIsACachedSweepPooledWithItsSeeds
  RunPictures.DrawnOnceThenCachedAndNothingElseChanges
  WorkflowStages.*)

function(privmap_test_suite name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main privmap_warnings)
  target_compile_definitions(${name} PRIVATE
    PRIVMAP_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    PRIVMAP_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    PRIVMAP_SHARED_DIR="${PRIVMAP_SHARED_DIR}")
  set(filter "*")
  if(PRIVMAP_SANITIZE)
    list(JOIN PRIVMAP_RELEASE_ONLY_TESTS ":" release_only)
    set(filter "*-${release_only}")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "${filter}")
endfunction()

privmap_test_suite(foundation_tests
  kernels/foundation/utf8_text_test.cpp
  kernels/foundation/number_range_test.cpp
  kernels/foundation/yaml_input_test.cpp
  kernels/foundation/setting_check_test.cpp
  kernels/foundation/output_path_test.cpp
  kernels/foundation/output_folder_test.cpp
)
target_link_libraries(foundation_tests PRIVATE privmap::foundation)

privmap_test_suite(stats_tests
  stats/bootstrap_test.cpp
  stats/paired_test.cpp
)
target_link_libraries(stats_tests PRIVATE privmap::stats TBB::tbb)

privmap_test_suite(kernels_tests
  kernels/kinematic_tree_test.cpp
  kernels/lane_kinematics_test.cpp
  kernels/collision_primitives_test.cpp
  kernels/triangle_scene_test.cpp
  kernels/cone_test.cpp
  kernels/ray_bundle_test.cpp
  kernels/occluder_scene_test.cpp
  kernels/visibility_test.cpp
  kernels/allocation_counter.cpp
  kernels/input_error_test.cpp
  kernels/yaml_input_keys_test.cpp
)
target_link_libraries(kernels_tests PRIVATE privmap::kernels privmap::foundation TBB::tbb)

privmap_test_suite(roadmap_tests
  roadmap/robot_model_test.cpp
  roadmap/fetch_reference_test.cpp
  roadmap/configuration_checker_test.cpp
  roadmap/lane_checker_test.cpp
  roadmap/self_collision_sampling_test.cpp
  roadmap/roadmap_builder_test.cpp
  roadmap/roadmap_file_test.cpp
  roadmap/graph_search_test.cpp
)
target_link_libraries(roadmap_tests PRIVATE privmap::roadmap privmap::labels urdfdom::urdfdom_model yaml-cpp)

privmap_test_suite(scenes_tests
  scenes/scene_loader_test.cpp
  scenes/crowd_test.cpp
  scenes/shipped_scenes_test.cpp
  scenes/lane_checker_shipped_test.cpp
  scenes/visibility_scene_test.cpp
  scenes/scene_hash_test.cpp
)
target_link_libraries(scenes_tests PRIVATE privmap::scenes)

privmap_test_suite(batch_tests
  batch/config_csv_test.cpp
  batch/cli_test.cpp
  batch/cli_reliability_test.cpp
  batch/visibility_commands_test.cpp
  batch/roadmap_command_test.cpp
  batch/shipped_roadmap_test.cpp
  batch/edge_labels_test.cpp
  batch/label_file_test.cpp
  batch/camera_labels_test.cpp
  batch/targeted_sweep_test.cpp
  batch/sweep_test.cpp
  batch/ompl_privacy_baseline_test.cpp
  batch/privacy_objective_test.cpp
  batch/privacy_cost_test.cpp
  batch/stage_api_test.cpp
  batch/experiment_test.cpp
  batch/run_command_test.cpp
  batch/run_replicates_test.cpp
  batch/run_kill_test.cpp
  batch/crowd_test.cpp
  batch/front_test.cpp
  batch/front_shipped_test.cpp
  batch/sweep_shipped_test.cpp
  batch/front_command_test.cpp
  batch/audit_test.cpp
  batch/audit_targets_test.cpp
  batch/experiment_planners_test.cpp
  batch/experiment_fronts_test.cpp
  batch/experiment_sensors_test.cpp
)
target_link_libraries(batch_tests PRIVATE privmap_cli privmap_bench privmap::fronts TBB::tbb)
target_compile_definitions(batch_tests PRIVATE PRIVMAP_EXE="$<TARGET_FILE:privmap>")
add_dependencies(batch_tests privmap)

# The viewer (batch/view): glTF read back by assimp, the page rendered by headless Chromium
# (PNG decoded with libpng), the view and export commands; apart so only these link assimp.
find_package(PNG REQUIRED)
privmap_test_suite(view_tests
  batch/view_gltf_test.cpp
  batch/view_render_test.cpp
  batch/view_command_test.cpp
  batch/view_run_test.cpp
)
target_link_libraries(view_tests PRIVATE privmap_cli assimp::assimp PNG::PNG)
target_compile_definitions(view_tests PRIVATE PRIVMAP_EXE="$<TARGET_FILE:privmap>")
add_dependencies(view_tests privmap)

# Planner studies (batch/planners): OMPL's planners on the tiny scene, apart from batch_tests so
# that the planners library builds and tests alone.
privmap_test_suite(planners_tests
  batch/planner_study_test.cpp
)
target_link_libraries(planners_tests PRIVATE privmap::planners privmap_cli TBB::tbb)

# The workflow library (batch/workflow): plans, stages one at a time, crowd shards and their
# merge, and the refusals; the command line's as a user meets them.
privmap_test_suite(workflow_tests
  workflow/workflow_test.cpp
)
target_link_libraries(workflow_tests PRIVATE privmap::workflow)
target_compile_definitions(workflow_tests PRIVATE PRIVMAP_EXE="$<TARGET_FILE:privmap>")
add_dependencies(workflow_tests privmap)

# Tests of the build rather than of the code run only in a plain build: an instrumented one
# (PRIVMAP_SANITIZE, PRIVMAP_FUZZ) installs libraries that need the sanitizer runtime, which the
# consumer does not link, and formatting does not depend on the build at all.
if(PRIVMAP_SANITIZE OR PRIVMAP_FUZZ)
  if(PRIVMAP_FUZZ)
    add_subdirectory(fuzz)
  endif()
  return()
endif()

# `import privmap` (tests/python/), when the module is built (PRIVMAP_BUILD_PYTHON).
if(TARGET privmap_python)
  add_subdirectory(python)
endif()

# The installed package, as a program outside this repository uses it: installs this build
# into a fresh prefix under the build tree, builds docs/examples against that prefix alone and
# runs the examples on a shipped scene (tests/package/consumer_test.cmake). About a minute on
# 2 cores, most of it compiling the examples: `ctest -L package` runs it alone.
add_test(NAME package.consumer
  COMMAND ${CMAKE_COMMAND}
          -DPRIVMAP_BUILD_DIR=${PROJECT_BINARY_DIR}
          -DPRIVMAP_SOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package
          -DGENERATOR=${CMAKE_GENERATOR}
          -DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}
          -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
          -DCONFIG=$<CONFIG>
          -P ${CMAKE_CURRENT_SOURCE_DIR}/package/consumer_test.cmake)
set_tests_properties(package.consumer PROPERTIES LABELS package TIMEOUT 300 PROCESSORS 2)

# Every C++ file as the committed .clang-format lays it out (scripts/check-format --fix
# reformats). Needs the git checkout and clang-format-14, both there when scripts/test runs.
find_program(PRIVMAP_CLANG_FORMAT clang-format-14)
if(PRIVMAP_CLANG_FORMAT AND EXISTS ${PROJECT_SOURCE_DIR}/.git)
  add_test(NAME format.clang_format COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-format)
  set_tests_properties(format.clang_format PROPERTIES LABELS format)
endif()

# The figure scripts' own tests, on Debian's interpreter (scripts/setup installs matplotlib and
# pandas for it); once, in the plain build: they run no C++.
if(EXISTS /usr/bin/python3 AND NOT PRIVMAP_SANITIZE)
  add_test(NAME scripts.plot_batch
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/plot_batch_test.py)
  set_tests_properties(scripts.plot_batch PROPERTIES LABELS scripts TIMEOUT 300)
  add_test(NAME scripts.plot_sweep_replicates
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/plot_sweep_replicates_test.py)
  set_tests_properties(scripts.plot_sweep_replicates PROPERTIES LABELS scripts TIMEOUT 120)
  add_test(NAME scripts.readme_claims
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/readme_claims_test.py)
  set_tests_properties(scripts.readme_claims PROPERTIES LABELS scripts TIMEOUT 60)
endif()

# The experiment through Snakemake (tests/workflow/snakemake_test.sh, on Debian's snakemake):
# here on 2 cores, killed midway and run again, and on a single-node Slurm started on localhost
# for the test (munged, slurmctld, slurmd; stopped when it ends). Each compares its results with
# privmap run's, byte for byte. About 20-60 s each; plain build only: they run whole experiments.
foreach(mode local kill slurm)
  add_test(NAME workflow.snakemake_${mode}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/workflow/snakemake_test.sh ${mode}
                   $<TARGET_FILE:privmap>)
  set_tests_properties(workflow.snakemake_${mode} PROPERTIES LABELS workflow TIMEOUT 300
                                                              PROCESSORS 2 RUN_SERIAL TRUE)
endforeach()

