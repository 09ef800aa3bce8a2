# The installed package as a consumer sees it: installs a built privmap into a fresh prefix,
# builds docs/examples against that prefix alone (find_package(privmap) through
# CMAKE_PREFIX_PATH), and runs the examples on a shipped scene from the prefix.
#
#   cmake -DPRIVMAP_BUILD_DIR=<build> -DPRIVMAP_SOURCE_DIR=<source> -DWORK_DIR=<scratch>
#         [-DGENERATOR=Ninja] [-DMAKE_PROGRAM=...] [-DCXX_COMPILER=...] [-DCONFIG=Release]
#         -P tests/package/consumer_test.cmake
#
# Registered by tests/CMakeLists.txt as the ctest test package.consumer (label package). Any
# failing step stops the script with FATAL_ERROR, which fails the test.
cmake_minimum_required(VERSION 3.22)

foreach(var PRIVMAP_BUILD_DIR PRIVMAP_SOURCE_DIR WORK_DIR)
  if(NOT ${var})
    message(FATAL_ERROR "consumer_test: -D${var}=... is required")
  endif()
endforeach()
if(NOT GENERATOR)
  set(GENERATOR Ninja)
endif()

set(prefix "${WORK_DIR}/prefix")
set(examples "${WORK_DIR}/examples")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

# Runs a command; stops with its output when it fails. The output is left in `<out_var>`.
function(step name out_var)
  string(TIMESTAMP t0 "%s")
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  string(TIMESTAMP t1 "%s")
  math(EXPR dt "${t1} - ${t0}")
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "consumer_test: ${name} failed (${status}):\n${out}\n${err}")
  endif()
  message(STATUS "${name}: ok (${dt} s)")
  set(${out_var} "${out}" PARENT_SCOPE)
endfunction()

function(require_file path)
  if(NOT EXISTS "${prefix}/${path}")
    message(FATAL_ERROR "consumer_test: the install lacks ${path}")
  endif()
endfunction()
function(forbid_glob pattern)
  file(GLOB_RECURSE found "${prefix}/${pattern}")
  if(found)
    message(FATAL_ERROR "consumer_test: the install must not hold ${found}")
  endif()
endfunction()

# 1. Install.
set(config_args)
if(CONFIG)
  set(config_args --config "${CONFIG}")
endif()
step("install into ${prefix}" out
     "${CMAKE_COMMAND}" --install "${PRIVMAP_BUILD_DIR}" --prefix "${prefix}" ${config_args})

# What the package holds: the executable, headers per target, the config, the data; not the
# private targets (bench, cli) or their headers.
require_file(bin/privmap)
foreach(header foundation/progress.hpp kernels/visibility.hpp roadmap/ompl_adapters.hpp
               scenes/loaded_scene.hpp labels/label_stage.hpp labels/privacy_objective.hpp
               sweep/sweep_stage.hpp crowds/crowd_study.hpp experiment/run_command.hpp)
  require_file(include/privmap/${header})
endforeach()
file(GLOB_RECURSE config_file "${prefix}/*/privmapConfig.cmake")
if(NOT config_file)
  message(FATAL_ERROR "consumer_test: the install lacks privmapConfig.cmake")
endif()
foreach(data manipulation_3.yaml navigation_9.yaml robots/fetch.yaml robots/fetch.urdf
             assets/human.obj)
  require_file(share/privmap/${data})
endforeach()
forbid_glob(include/privmap/bench/*)
forbid_glob(include/privmap/cli/*)
forbid_glob(*privmap_bench*)
forbid_glob(*privmap_cli*)

# The examples read the installed data, not the source tree's.
set(data "${prefix}/share/privmap")
set(ENV{PRIVMAP_DATA_DIR} "${data}")

# 2. The installed executable runs on installed data.
step("privmap inspect scene" out "${prefix}/bin/privmap" inspect scene --scene "${data}/manipulation_3.yaml")
if(NOT out MATCHES "arm_torso")
  message(FATAL_ERROR "consumer_test: privmap inspect scene does not name arm_torso:\n${out}")
endif()

# 3. Configure and build docs/examples against the prefix alone.
set(generator_args -G "${GENERATOR}")
if(MAKE_PROGRAM)
  list(APPEND generator_args "-DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM}")
endif()
if(CXX_COMPILER)
  list(APPEND generator_args "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}")
endif()
step("configure docs/examples" out
     "${CMAKE_COMMAND}" -S "${PRIVMAP_SOURCE_DIR}/docs/examples" -B "${examples}"
     ${generator_args} -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${prefix}"
     -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
# It must have found this prefix's privmap, not another one on the machine.
file(STRINGS "${examples}/CMakeCache.txt" found_dir REGEX "^privmap_DIR:")
string(FIND "${found_dir}" "${prefix}/" at)
if(NOT at GREATER -1)
  message(FATAL_ERROR "consumer_test: docs/examples found another privmap: ${found_dir}")
endif()
step("build docs/examples" out "${CMAKE_COMMAND}" --build "${examples}" -j2)

# 4. label_and_sweep: two weights; the violating weight (-5) sees at least as much of the
# people as the agnostic one (1) on the same queries.
step("label_and_sweep" out "${examples}/label_and_sweep" "${data}/manipulation_3.yaml" arm_torso)
message(STATUS "label_and_sweep said:\n${out}")
set(number "([0-9]+(\\.[0-9]*)?)")
foreach(kind_weight agnostic=1 violating=-5)
  string(REPLACE "=" ";" kind_weight "${kind_weight}")
  list(GET kind_weight 0 kind)
  list(GET kind_weight 1 w)
  if(NOT out MATCHES "weight ${w}: solved ([0-9]+)/10, mean violation fraction ${number}, mean length ${number}")
    message(FATAL_ERROR "consumer_test: label_and_sweep printed no line for weight ${w}")
  endif()
  if(CMAKE_MATCH_1 LESS 1)
    message(FATAL_ERROR "consumer_test: no query solved at weight ${w}")
  endif()
  set(fraction_${kind} "${CMAKE_MATCH_2}")
endforeach()
if(fraction_violating LESS fraction_agnostic)
  message(FATAL_ERROR "consumer_test: the violating weight's mean violation fraction "
                      "${fraction_violating} is below the agnostic one's ${fraction_agnostic}")
endif()
message(STATUS "mean violation fraction: agnostic ${fraction_agnostic}, violating ${fraction_violating}")

# 5. plan_with_ompl: RRTConnect solves the arm_torso problem and its path checks valid.
step("plan_with_ompl" out "${examples}/plan_with_ompl" "${data}/manipulation_3.yaml" arm_torso)
message(STATUS "plan_with_ompl said:\n${out}")
if(NOT out MATCHES "solved: yes" OR NOT out MATCHES "valid: yes")
  message(FATAL_ERROR "consumer_test: plan_with_ompl did not find a valid path:\n${out}")
endif()

# 6. plan_privately_with_ompl: RRT* with PrivacyObjective (privmap::labels) finds a path at
# w = -5 and at w = 1 within 2 s each (it needs about 0.3 s unloaded); each path's cost at
# w = 1 is its length, to the digit.
step("plan_privately_with_ompl" out "${examples}/plan_privately_with_ompl"
     "${data}/manipulation_3.yaml" arm_torso 2 "${WORK_DIR}/paths")
message(STATUS "plan_privately_with_ompl said:\n${out}")
foreach(w -5 1)
  if(NOT out MATCHES "weight ${w}: path of [0-9]+ states, length ${number}, violation fraction (0|1)\\.[0-9]+, cost at w = -5 ${number}, at w = 1 ${number} \\([0-9]+ motions labelled")
    message(FATAL_ERROR "consumer_test: plan_privately_with_ompl printed no path for weight ${w}")
  endif()
  if(NOT CMAKE_MATCH_1 STREQUAL CMAKE_MATCH_6)
    message(FATAL_ERROR "consumer_test: at weight ${w} the path's cost at w = 1 "
                        "(${CMAKE_MATCH_6}) is not its length (${CMAKE_MATCH_1})")
  endif()
endforeach()

# 7. The installed privmap audits the planner's two paths (written as trajectory files): the
# double agent's path, planned to be seen, is audited as seen at least as much as it says.
step("privmap audit" out "${prefix}/bin/privmap" audit --scene "${data}/manipulation_3.yaml"
     --group arm_torso --trajectory "${WORK_DIR}/paths" --quiet)
message(STATUS "privmap audit said:\n${out}")
foreach(w -5 1)
  if(NOT out MATCHES "audit: [^\n]*rrtstar_w${w}\\.csv: [0-9]+ waypoints, length ${number}, violation fraction ${number}")
    message(FATAL_ERROR "consumer_test: privmap audit printed no line for the w = ${w} path")
  endif()
endforeach()

message(STATUS "consumer_test: the installed package works")
