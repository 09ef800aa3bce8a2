# privmap::fronts — every privacy weight at once: per query, the hull of the (violation,
# unseen length) trade-off with the weight interval of each vertex, the full Pareto front
# (BOA*), length budgets, and the tables that describe them.
privmap_add_library(fronts
  src/front_point.cpp
  src/goal_bounds.cpp
  src/query_hull.cpp
  src/hull_search.cpp
  src/bi_objective_search.cpp
  src/trade_offs.cpp
  src/length_budgets.cpp
  src/weight_curves.cpp
  src/hull_sweep.cpp
  src/hull_paths.cpp
  src/front_outputs.cpp
  src/front_stage.cpp
)
target_link_libraries(privmap_fronts PUBLIC privmap::sweep privmap::labels PRIVATE TBB::tbb)
