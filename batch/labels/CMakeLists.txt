# privmap::labels — what the camera sees along every roadmap edge (edge labels, the serial
# labeller and its parallel driver, the label file) and the privacy costs built on them, as
# edge costs and as an OMPL optimization objective.
privmap_add_library(labels
  src/privacy_cost.cpp
  src/edge_labeller.cpp
  src/label_file.cpp
  src/label_rig.cpp
  src/label_focus.cpp
  src/label_settings.cpp
  src/label_stage.cpp
  src/privacy_objective.cpp
)
target_link_libraries(privmap_labels PUBLIC privmap::scenes privmap::roadmap privmap::kernels
                                            privmap::foundation TBB::tbb)
