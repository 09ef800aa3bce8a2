# libFuzzer targets for privmap's loaders (PRIVMAP_FUZZ; docs/testing.md). Each target is one
# file feeding bytes to one loader; scripts/fuzz builds them, makes their seed corpora and runs
# them. Inputs that once found a bug live in regressions/<target>/ and are replayed by ctest.

# The work folder, InputError rule and resealing every target shares, and the tiny scene's
# roadmap and label files (seeds of the binary targets, the roadmap labels are checked against).
add_library(privmap_fuzz_support STATIC fuzz_support.cpp tiny_files.cpp)
target_link_libraries(privmap_fuzz_support PUBLIC privmap::labels PRIVATE privmap_warnings)
target_compile_definitions(privmap_fuzz_support PRIVATE
  PRIVMAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PRIVMAP_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")

# fuzz_<name>, built from <name>_fuzz.cpp and linked with libFuzzer's main; its regressions,
# if any, run once each as the test fuzz.<name>.regressions.
function(privmap_fuzz_target name)
  add_executable(fuzz_${name} ${name}_fuzz.cpp)
  target_link_libraries(fuzz_${name} PRIVATE privmap_fuzz_support privmap_warnings ${ARGN})
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  set(regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  if(EXISTS ${regressions})
    # -runs=0 with a folder: each input once. A failing one is copied to the build folder.
    add_test(NAME fuzz.${name}.regressions
             COMMAND fuzz_${name} -runs=0 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/failed-
                     ${regressions})
    set_tests_properties(fuzz.${name}.regressions PROPERTIES LABELS fuzz)
  endif()
endfunction()

privmap_fuzz_target(scene_loader privmap::scenes)
privmap_fuzz_target(experiment_loader privmap::experiment)
privmap_fuzz_target(config_csv privmap_cli)
privmap_fuzz_target(roadmap_file privmap::roadmap)
privmap_fuzz_target(label_file privmap::labels)

add_executable(fuzz_make_seeds make_seeds.cpp)
target_link_libraries(fuzz_make_seeds PRIVATE privmap_fuzz_support privmap_warnings)

# Everything scripts/fuzz needs, one build target.
add_custom_target(fuzz_all DEPENDS fuzz_scene_loader fuzz_experiment_loader fuzz_config_csv
                                   fuzz_roadmap_file fuzz_label_file fuzz_make_seeds)
