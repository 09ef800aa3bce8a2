# privmap::stats — uncertainty for every mean the reports print: percentile bootstrap intervals
# over queries, two-level (roadmap, then queries) bootstrap over replicates, paired differences
# with the Wilcoxon signed-rank test, and the roadmap/query variance split. Plain numbers in,
# plain numbers out: it knows nothing of robots, files or privacy (docs/statistics.md).
privmap_add_library(stats
  src/bootstrap.cpp
  src/wilcoxon.cpp
  src/variance_split.cpp
  src/paired_difference.cpp
)
target_link_libraries(privmap_stats PRIVATE TBB::tbb)
