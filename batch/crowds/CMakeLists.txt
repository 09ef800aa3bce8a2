# privmap::crowds — crowds on a roadmap built without them: masks, labels with and without
# occlusion, and the same queries on both, for many crowd sizes and seeds.
privmap_add_library(crowds
  src/crowd_instance.cpp
  src/crowd_study.cpp
  src/nested_crowd.cpp
  src/crowd_outputs.cpp
)
target_link_libraries(privmap_crowds PUBLIC privmap::sweep privmap::labels PRIVATE TBB::tbb)
