#pragma once
// The shipped case studies the benchmarks measure (scene file in the data folder, group).

namespace privmap::batch {

struct BenchCase {
  const char* scene;
  const char* group;
};

/// One case per group: the three-person counter (arm_torso) and the work floor (base_head).
inline constexpr BenchCase kGroupCases[] = {{"manipulation_3.yaml", "arm_torso"},
                                            {"navigation_9.yaml", "base_head"}};

/// All three of the paper's case studies.
inline constexpr BenchCase kPaperCases[] = {{"manipulation_1.yaml", "arm_torso"},
                                            {"manipulation_3.yaml", "arm_torso"},
                                            {"navigation_9.yaml", "base_head"}};

}  // namespace privmap::batch
