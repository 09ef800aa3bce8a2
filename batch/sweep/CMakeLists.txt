# privmap::sweep — the paper's experiment on cached labels: queries drawn once, a search per
# (query, weight), and the tables (runs, timings, summary) that describe the result.
privmap_add_library(sweep
  src/sweep_queries.cpp
  src/sweep.cpp
  src/sweep_focus.cpp
  src/sweep_outputs.cpp
  src/sweep_stage.cpp
  src/run_table.cpp
)
target_link_libraries(privmap_sweep PUBLIC privmap::labels privmap::stats PRIVATE TBB::tbb)
