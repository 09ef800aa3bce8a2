#include "privmap/cli/allowed_collisions_io.hpp"

#include <sstream>

#include "privmap/foundation/atomic_file.hpp"

namespace privmap::batch {

std::size_t writeAllowedCollisions(const std::filesystem::path& robot_description,
                                   const roadmap::SelfCollisionSampling& settings,
                                   const std::filesystem::path& output) {
  const roadmap::RobotModel robot = roadmap::RobotModel::load(robot_description, false);
  const auto allowed = roadmap::sampleAllowedCollisions(robot, settings);
  std::ostringstream yaml;
  yaml << "# Link pairs exempt from self-collision tests, found by sampling "
       << settings.samples << " random configurations.\n"
       << "# Regenerate: privmap robot allowed-collisions --robot " << robot_description.filename().string()
       << " --samples " << settings.samples << " --seed " << settings.seed << " -o "
       << output.filename().string() << "\n"
       << "generated_by: privmap robot allowed-collisions\n"
       << "samples: " << settings.samples << "\n"
       << "seed: " << settings.seed << "\n"
       << "pairs:\n";
  for (const auto& a : allowed)
    yaml << "  - [" << robot.linkNames()[a.link_a] << ", " << robot.linkNames()[a.link_b] << ", "
         << a.reason << "]\n";
  writeFileAtomically(output, yaml.str());
  return allowed.size();
}

}  // namespace privmap::batch
