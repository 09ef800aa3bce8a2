# privmap::sensors — the cameras-and-targets study (docs/cameras.md): on labels of several
# cameras, what each camera and all of them see on the paths each one plans, and what a
# double agent targeting one person gets out of it; all from the cached labels.
privmap_add_library(sensors
  src/sensor_study.cpp
  src/sensor_outputs.cpp
)
target_link_libraries(privmap_sensors PUBLIC privmap::sweep privmap::stats privmap::labels
                                             PRIVATE TBB::tbb)
