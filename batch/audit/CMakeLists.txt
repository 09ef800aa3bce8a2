# privmap::audit — what a camera saw along any trajectory (a planner's, a recorded one): dense
# labels between its waypoints, who was in view when, and, against a labelled roadmap, where
# the trajectory sits on its query's privacy trade-off and which weights it is consistent with.
privmap_add_library(audit
  src/trajectory_labels.cpp
  src/implied_weights.cpp
  src/trajectory_audit.cpp
  src/audit_outputs.cpp
  src/audit_stage.cpp
)
target_link_libraries(privmap_audit PUBLIC privmap::fronts privmap::sweep privmap::labels
                                           nlohmann_json::nlohmann_json PRIVATE TBB::tbb)
