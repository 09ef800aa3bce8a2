# privmap_bench — `privmap bench`: the real code paths timed, as ratios measured in one run.
# Private: linked by the executable and the tests, never installed.
privmap_add_library(bench PRIVATE_TARGET
  src/bench.cpp
  src/bench_roadmap.cpp
  src/bench_checker.cpp
  src/bench_scale.cpp
  src/bench_visibility.cpp
  src/bench_label.cpp
  src/bench_sweep.cpp
  src/bench_search.cpp
  src/bench_crowds.cpp
  src/bench_front.cpp
  src/label_setting_baseline.cpp
  src/ompl_privacy_baseline.cpp
)
target_link_libraries(privmap_bench PUBLIC privmap::crowds privmap::fronts privmap::sweep
                                           privmap::labels
                                           nlohmann_json::nlohmann_json PRIVATE TBB::tbb)
