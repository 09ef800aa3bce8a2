#include "privmap/cli/allowed_collisions_io.hpp"

#include <CLI/CLI.hpp>
#include <iostream>
#include <sstream>

#include "privmap/cli/commands.hpp"
#include "privmap/cli/option_checks.hpp"
#include "privmap/foundation/atomic_file.hpp"
#include "privmap/foundation/output_path.hpp"

namespace privmap::batch {

std::size_t writeAllowedCollisions(const std::filesystem::path& robot_description,
                                   const roadmap::SelfCollisionSampling& settings,
                                   const std::filesystem::path& output) {
  requireSafeOutput("-o", output, {{"--robot", robot_description}});
  const roadmap::RobotModel robot = roadmap::RobotModel::load(robot_description, false);
  const auto allowed = roadmap::sampleAllowedCollisions(robot, settings);
  std::ostringstream yaml;
  yaml << "# Link pairs exempt from self-collision tests, found by sampling " << settings.samples
       << " random configurations.\n"
       << "# Regenerate: privmap robot allowed-collisions --robot "
       << robot_description.filename().string() << " --samples " << settings.samples << " --seed "
       << settings.seed << " -o " << output.filename().string() << "\n"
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

void addRobotCommand(CLI::App& app) {
  auto* robot = app.add_subcommand("robot", "Tools for robot descriptions");
  robot->require_subcommand(1);
  auto* acm = robot->add_subcommand(
      "allowed-collisions", "Sample the robot and write the link pairs exempt from self-collision");
  struct Args {
    std::string robot, output;
    roadmap::SelfCollisionSampling settings;
    double samples = static_cast<double>(roadmap::SelfCollisionSampling{}.samples);
  };
  auto args = std::make_shared<Args>();
  acm->add_option("--robot", args->robot, "Robot description YAML")->required();
  acm->add_option("--samples", args->samples, "Random configurations (at least 10000)")
      ->capture_default_str();
  acm->add_option("--seed", args->settings.seed, "Random seed")
      ->check(wholeNumber())
      ->capture_default_str();
  acm->add_option("-o,--output", args->output, "Output YAML")->required();
  acm->callback([args] {
    require(roadmap::checkSampleCount(args->samples), "--samples", {});
    args->settings.samples = static_cast<std::size_t>(args->samples);
    const std::size_t n = writeAllowedCollisions(args->robot, args->settings, args->output);
    std::cerr << "wrote " << n << " allowed pairs to " << args->output << '\n';
  });
}

}  // namespace privmap::batch
