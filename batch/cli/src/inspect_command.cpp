#include <CLI/CLI.hpp>
#include <iostream>

#include "privmap/cli/commands.hpp"
#include "privmap/cli/inspect.hpp"
#include "privmap/cli/inspect_visibility.hpp"
#include "privmap/cli/option_checks.hpp"
#include "privmap/labels/label_settings.hpp"

namespace privmap::batch {

namespace {

struct InspectArgs {
  std::string scene, group, configs;
  std::string model = "rays", occlusion = "on";
  kernels::VisibilitySettings visibility;
  double rays = kernels::kDefaultRayCount;
  bool allow_large = false;
};

}  // namespace

void addInspectCommand(CLI::App& app) {
  auto* inspect =
      app.add_subcommand("inspect", "Describe a scene, poses or collisions as JSON lines");
  inspect->require_subcommand(1);
  auto args = std::make_shared<InspectArgs>();

  auto* scene = inspect->add_subcommand("scene", "Groups, privacy regions, camera, obstacles");
  scene->add_option("--scene", args->scene, "Scene YAML")->required();
  scene->callback([args] { inspectScene(args->scene, std::cout); });

  auto* fk = inspect->add_subcommand("fk", "World pose of every link and of the camera, per row");
  auto* collision = inspect->add_subcommand("collision", "Validity of each configuration row");
  for (auto* sub : {fk, collision}) {
    sub->add_option("--scene", args->scene, "Scene YAML")->required();
    sub->add_option("--group", args->group, "Planning group")->required();
    sub->add_option("--configs", args->configs, "CSV: header of joint names, one row each")
        ->required();
  }
  auto* visibility = inspect->add_subcommand(
      "visibility", "Privacy regions the camera sees, exposure and rays per region, per row");
  visibility->add_option("--scene", args->scene, "Scene YAML")->required();
  visibility->add_option("--group", args->group, "Planning group")->required();
  visibility->add_option("--configs", args->configs, "CSV: header of joint names, one row each")
      ->required();
  visibility->add_option("--model", args->model, "rays (Embree bundle) or analytic (exact cone)")
      ->check(CLI::IsMember({"rays", "analytic"}))
      ->capture_default_str();
  visibility
      ->add_option("--occlusion", args->occlusion, "Humans and obstacles hide what is behind them")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  visibility->add_option("--rays", args->rays, "Rays in the bundle")->capture_default_str();
  addAllowLargeFlag(*visibility, args->allow_large);
  visibility->callback([args] {
    args->visibility =
        visibilitySettings(args->model, args->occlusion, args->rays, args->allow_large);
    inspectVisibility(args->scene, args->group, args->configs, args->visibility, std::cout);
  });
  fk->callback([args] { inspectFk(args->scene, args->group, args->configs, std::cout); });
  collision->callback(
      [args] { inspectCollision(args->scene, args->group, args->configs, std::cout); });
}

}  // namespace privmap::batch
