// The privmap command line: parses arguments and dispatches to batch/. Every failure becomes
// one line on stderr and a non-zero exit status.

#include <CLI/CLI.hpp>

#include <iostream>

#include "privmap/cli/allowed_collisions_io.hpp"
#include "privmap/bench/bench.hpp"
#include "privmap/cli/inspect.hpp"
#include "privmap/cli/inspect_visibility.hpp"
#include "privmap/cli/label_command.hpp"
#include "privmap/cli/export_command.hpp"
#include "privmap/cli/roadmap_command.hpp"
#include "privmap/experiment/run_command.hpp"
#include "privmap/cli/sweep_command.hpp"
#include "privmap/labels/privacy_cost.hpp"
#include "privmap/kernels/embree_device.hpp"
#include "privmap/foundation/input_error.hpp"

namespace {

using namespace privmap;

struct InspectArgs {
  std::string scene, group, configs;
  std::string model = "rays", occlusion = "on";
  kernels::VisibilitySettings visibility;
};

void addInspect(CLI::App& app) {
  auto* inspect = app.add_subcommand("inspect", "Describe a scene, poses or collisions as JSON lines");
  inspect->require_subcommand(1);
  auto args = std::make_shared<InspectArgs>();

  auto* scene = inspect->add_subcommand("scene", "Groups, privacy regions, camera, obstacles");
  scene->add_option("--scene", args->scene, "Scene YAML")->required();
  scene->callback([args] { batch::inspectScene(args->scene, std::cout); });

  auto* fk = inspect->add_subcommand("fk", "World pose of every link and of the camera, per row");
  auto* collision = inspect->add_subcommand("collision", "Validity of each configuration row");
  for (auto* sub : {fk, collision}) {
    sub->add_option("--scene", args->scene, "Scene YAML")->required();
    sub->add_option("--group", args->group, "Planning group")->required();
    sub->add_option("--configs", args->configs, "CSV: header of joint names, one row each")->required();
  }
  auto* visibility = inspect->add_subcommand(
      "visibility", "Privacy regions the camera sees, exposure and rays per region, per row");
  visibility->add_option("--scene", args->scene, "Scene YAML")->required();
  visibility->add_option("--group", args->group, "Planning group")->required();
  visibility->add_option("--configs", args->configs, "CSV: header of joint names, one row each")->required();
  visibility->add_option("--model", args->model, "rays (Embree bundle) or analytic (exact cone)")
      ->check(CLI::IsMember({"rays", "analytic"}))
      ->capture_default_str();
  visibility->add_option("--occlusion", args->occlusion, "Humans and obstacles hide what is behind them")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  visibility->add_option("--rays", args->visibility.rays, "Rays in the bundle")->capture_default_str();
  visibility->callback([args] {
    args->visibility.model = args->model == "rays" ? kernels::VisibilityModel::Rays
                                                   : kernels::VisibilityModel::Analytic;
    args->visibility.occlusion = args->occlusion == "on";
    batch::inspectVisibility(args->scene, args->group, args->configs, args->visibility, std::cout);
  });
  fk->callback([args] { batch::inspectFk(args->scene, args->group, args->configs, std::cout); });
  collision->callback(
      [args] { batch::inspectCollision(args->scene, args->group, args->configs, std::cout); });
}

void addRobot(CLI::App& app) {
  auto* robot = app.add_subcommand("robot", "Tools for robot descriptions");
  robot->require_subcommand(1);
  auto* acm = robot->add_subcommand(
      "allowed-collisions", "Sample the robot and write the link pairs exempt from self-collision");
  struct Args {
    std::string robot, output;
    roadmap::SelfCollisionSampling settings;
  };
  auto args = std::make_shared<Args>();
  acm->add_option("--robot", args->robot, "Robot description YAML")->required();
  acm->add_option("--samples", args->settings.samples, "Random configurations")->capture_default_str();
  acm->add_option("--seed", args->settings.seed, "Random seed")->capture_default_str();
  acm->add_option("-o,--output", args->output, "Output YAML")->required();
  acm->callback([args] {
    const std::size_t n = batch::writeAllowedCollisions(args->robot, args->settings, args->output);
    std::cerr << "wrote " << n << " allowed pairs to " << args->output << '\n';
  });
}

void addRoadmap(CLI::App& app) {
  auto* cmd = app.add_subcommand("roadmap", "Build a PRM* roadmap of a group in a scene");
  struct Args {
    batch::RoadmapCommandOptions options;
    std::size_t vertices = 0;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("--scene", args->options.scene, "Scene YAML")->required();
  cmd->add_option("--group", args->options.group, "Planning group")->required();
  cmd->add_option("--vertices", args->vertices, "Milestones (default: per group, see README)");
  cmd->add_option("--seed", args->options.seed, "Random seed")->capture_default_str();
  cmd->add_option("--builder", args->options.builder, "parallel (TBB) or ompl (PRMstar)")
      ->check(CLI::IsMember({"parallel", "ompl"}))
      ->capture_default_str();
  cmd->add_option("--threads", args->options.threads, "Threads (0: all cores)")->capture_default_str();
  cmd->add_flag("--quiet", args->options.quiet, "No progress bar");
  cmd->add_option("-o,--output", args->options.output, "Roadmap file to write")->required();
  cmd->callback([args, cmd] {
    if (cmd->count("--vertices")) args->options.vertices = args->vertices;
    batch::buildRoadmapCommand(args->options, std::cout);
  });
}

void addExport(CLI::App& app) {
  auto* cmd = app.add_subcommand("export", "Write a roadmap as GraphML (networkx, OMPL layout) or JSON");
  auto options = std::make_shared<batch::ExportOptions>();
  cmd->add_option("--roadmap", options->roadmap, "Roadmap file")->required();
  cmd->add_option("--labels", options->labels, "Label file of the roadmap (adds V, exposure, seen lengths)");
  cmd->add_option("--format", options->format, "graphml or json")
      ->check(CLI::IsMember({"graphml", "json"}))
      ->required();
  cmd->add_option("-o,--output", options->output, "Output file")->required();
  cmd->callback([options] { batch::exportCommand(*options); });
}

void addLabel(CLI::App& app) {
  auto* cmd = app.add_subcommand("label", "Label every roadmap edge with what the camera sees");
  struct Args {
    batch::LabelCommandOptions options;
    std::string model = "rays", occlusion = "on";
    std::size_t rays = kernels::kDefaultRayCount;
    double resolution = 0.0;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("--scene", args->options.scene, "Scene YAML")->required();
  cmd->add_option("--roadmap", args->options.roadmap, "Roadmap file of a group of the scene")->required();
  cmd->add_option("--model", args->model, "rays (Embree bundle) or analytic (exact cone)")
      ->check(CLI::IsMember({"rays", "analytic"}))
      ->capture_default_str();
  cmd->add_option("--occlusion", args->occlusion, "Humans and obstacles hide what is behind them")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  cmd->add_option("--rays", args->rays, "Rays in the bundle")->capture_default_str();
  cmd->add_option("--resolution", args->resolution,
                  "Longest segment (default: the roadmap's motion-check resolution)");
  cmd->add_option("--threads", args->options.threads, "Threads (0: all cores)")->capture_default_str();
  cmd->add_flag("--quiet", args->options.quiet, "No progress bar");
  cmd->add_option("-o,--output", args->options.output, "Label file to write")->required();
  cmd->callback([args, cmd] {
    args->options.visibility = batch::visibilitySettings(args->model, args->occlusion, args->rays);
    if (cmd->count("--resolution")) args->options.resolution = args->resolution;
    batch::labelCommand(args->options, std::cout);
  });
}

void addSweep(CLI::App& app, const std::string& command_line) {
  auto* cmd = app.add_subcommand("sweep", "Answer random queries for every privacy weight on cached labels");
  struct Args {
    batch::SweepOptions options;
    std::string weights = batch::formatPrivacyWeights(batch::paperWeights());
  };
  auto args = std::make_shared<Args>();
  args->options.command = command_line;
  cmd->add_option("--scene", args->options.scene, "Scene YAML")->required();
  cmd->add_option("--roadmap", args->options.roadmap, "Roadmap file")->required();
  cmd->add_option("--labels", args->options.labels, "Label file of the roadmap")->required();
  cmd->add_option("--weights", args->weights, "Privacy weights, |w| >= 1, comma-separated")
      ->capture_default_str();
  cmd->add_option("--queries", args->options.queries, "Random start/goal pairs")->capture_default_str();
  cmd->add_option("--seed", args->options.seed, "Seed of the queries")->capture_default_str();
  cmd->add_flag("--query-vertices", args->options.query_vertices,
                "Start and goal among roadmap vertices (no connection edges)");
  cmd->add_flag("--save-paths", args->options.save_paths, "Also write paths.jsonl");
  cmd->add_option("--threads", args->options.threads, "Threads (0: all cores)")->capture_default_str();
  cmd->add_option("-o,--output", args->options.output, "Output folder")->required();
  cmd->callback([args] {
    args->options.weights = batch::parsePrivacyWeights(args->weights, "--weights");
    batch::sweepCommand(args->options, std::cout);
  });
}

void addRun(CLI::App& app, const std::string& command_line) {
  auto* cmd = app.add_subcommand("run", "Run every stage of an experiment, cached by the hashes of their inputs");
  auto options = std::make_shared<batch::RunOptions>();
  options->command = command_line;
  cmd->add_option("experiment", options->experiment, "Experiment YAML")->required();
  cmd->add_option("-o,--output", options->output, "Output folder (default: out/<experiment name>)");
  cmd->add_option("--threads", options->threads, "Threads (0: all cores)")->capture_default_str();
  cmd->add_flag("!--no-plots", options->plots, "Do not draw figures");
  cmd->callback([options] { batch::runExperiment(*options, std::cout, std::cerr); });
}

void addBench(CLI::App& app) {
  auto* bench = app.add_subcommand("bench", "Measure the real code paths; JSON report on stdout");
  auto name = std::make_shared<std::string>();
  auto options = std::make_shared<batch::BenchOptions>();
  bench->add_option("name", *name, "Benchmark to run (default: all)")
      ->check(CLI::IsMember(batch::benchmarkNames()));
  bench->add_flag("--quick", options->quick, "Short runs (smoke test)");
  bench->add_option("--threads", options->threads, "Threads for the parallel measurements")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  bench->callback([name, options] { batch::runBenchmarks(*name, *options, std::cout); });
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"privmap: what a robot's camera sees of people while it plans"};
  app.require_subcommand(1);
  addInspect(app);
  addRoadmap(app);
  addLabel(app);
  addExport(app);
  std::string command_line = "privmap";
  for (int i = 1; i < argc; ++i) command_line += std::string(" ") + argv[i];
  addSweep(app, command_line);
  addRun(app, command_line);
  addRobot(app);
  addBench(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const privmap::InputError& e) {
    std::cerr << "privmap: error: " << e.what() << '\n';
    return 1;
  } catch (const privmap::kernels::EmbreeError& e) {
    std::cerr << "privmap: embree error: " << e.what() << '\n';
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "privmap: error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
