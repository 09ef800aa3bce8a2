# privmap::planners — planner studies: OMPL's planners (path length or the privacy objective)
# on the sweep's queries through ompl::tools::Benchmark, each path labelled densely with both
# camera models and compared with the roadmap's trade-off for the same query.
privmap_add_library(planners
  src/planner_registry.cpp
  src/planner_study_settings.cpp
  src/path_privacy.cpp
  src/front_gap.cpp
  src/benchmark_log.cpp
  src/ompl_seeding.cpp
  src/planner_study.cpp
  src/planner_outputs.cpp
  src/planner_stage.cpp
)
target_link_libraries(privmap_planners PUBLIC privmap::fronts privmap::sweep privmap::labels)
