# privmap::kernels — hot, data-parallel inner loops on flat data. No file I/O, no OMPL.
# The visibility kernel is split by concern under src/visibility/ (its files' headers say what
# each holds); its private headers are included as "visibility/...".
set(PRIVMAP_VISIBILITY_SOURCES
  src/visibility/kernel.cpp        # the kernel class: constructor, evaluate, the steps of a pose
  src/visibility/buffers.cpp       # a Workspace's arrays, slot preparation, the result
  src/visibility/tile_loops.cpp    # the portable cull and tile loops (target_clones)
  src/visibility/embree_trace.cpp  # Embree packets and single rays, traceRayBatch
  src/visibility/exhaustive.cpp    # the exhaustive reference, the all-rays bound
)
set(PRIVMAP_VISIBILITY_AVX512 FALSE)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64|i[3-6]86)$")
  set(PRIVMAP_VISIBILITY_AVX512 TRUE)
  list(APPEND PRIVMAP_VISIBILITY_SOURCES src/visibility/avx512.cpp)  # the AVX-512 loops
endif()

# The lane collision kernel (lane_collision.hpp): its loops once per instruction set.
set(PRIVMAP_LANE_SOURCES src/lanes/portable.cpp)
if(PRIVMAP_VISIBILITY_AVX512)
  list(APPEND PRIVMAP_LANE_SOURCES src/lanes/avx512.cpp)
endif()

privmap_add_library(kernels
  src/kinematic_tree.cpp
  src/lane_kinematics.cpp
  src/lane_collision.cpp
  ${PRIVMAP_LANE_SOURCES}
  src/collision_primitives.cpp
  src/collision_world.cpp
  src/robot_spheres.cpp
  src/embree_device.cpp
  src/triangle_scene.cpp
  src/embree_mesh.cpp
  src/cone.cpp
  src/ray_bundle.cpp
  src/occluder_scene.cpp
  ${PRIVMAP_VISIBILITY_SOURCES}
)
target_include_directories(privmap_kernels PRIVATE src)
target_link_libraries(privmap_kernels
  PUBLIC Eigen3::Eigen
  PRIVATE embree)

# The visibility kernel's tile loop must vectorise: no errno from sqrt, and comparisons that may
# be evaluated unconditionally (neither changes a result). The ray-sphere entry is evaluated in
# the tile loop (tile_loops.cpp, avx512.cpp), in the second stage (kernel.cpp) and in the
# exhaustive reference (exhaustive.cpp), which must agree bit for bit: no contraction into FMAs
# that one loop may get and another not. Every visibility file gets the same options, so that
# none computes differently from what it did as one file.
set(PRIVMAP_VISIBILITY_FP_OPTIONS -ffp-contract=off -fno-math-errno -fno-trapping-math)
set_source_files_properties(${PRIVMAP_VISIBILITY_SOURCES} PROPERTIES
  COMPILE_OPTIONS "${PRIVMAP_VISIBILITY_FP_OPTIONS}")

# ISA flags only where the hot code is: avx512.cpp alone is compiled for AVX-512, and only for
# what cpuHasAvx512() checks at run time (AVX-512F; POPCNT comes with every AVX-512 CPU). No BW,
# DQ or VL: the compiler could then emit instructions a CPU with AVX-512F alone lacks. The kernel
# calls this file's functions only where the check holds; see src/visibility/tile_job.hpp for
# why that file includes no inline function it could share with the portable files.
if(PRIVMAP_VISIBILITY_AVX512)
  set_source_files_properties(src/visibility/avx512.cpp PROPERTIES
    COMPILE_OPTIONS "${PRIVMAP_VISIBILITY_FP_OPTIONS};-mavx512f;-mpopcnt")
endif()

# The lane loops reproduce forwardKinematics' poses bit for bit: no FMA contraction (the AVX-512
# copy could otherwise contract where the portable one cannot), no errno from sqrt (so it
# vectorises): the visibility files' options. ISA flags only on the AVX-512 copy, and only
# AVX-512F (what laneIsa() checks).
set_source_files_properties(${PRIVMAP_LANE_SOURCES} PROPERTIES
  COMPILE_OPTIONS "${PRIVMAP_VISIBILITY_FP_OPTIONS}")
if(PRIVMAP_VISIBILITY_AVX512)
  set_source_files_properties(src/lanes/avx512.cpp PROPERTIES
    COMPILE_OPTIONS "${PRIVMAP_VISIBILITY_FP_OPTIONS};-mavx512f")
endif()
