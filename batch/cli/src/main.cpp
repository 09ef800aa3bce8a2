// The privmap command line: one subcommand per file (commands.hpp), each parsing its options
// and calling the library. Every failure becomes one line on stderr, "privmap: error: …", and
// an exit status: 1 for bad input or a failed stage, 2 for a usage error (an unknown option, a
// missing or malformed value), 130 when Ctrl-C or SIGTERM stopped a long stage cleanly (no
// partial output).

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <new>

#include "privmap/cli/commands.hpp"
#include "privmap/cli/interrupt.hpp"
#include "privmap/foundation/input_error.hpp"
#include "privmap/foundation/progress.hpp"
#include "privmap/kernels/embree_device.hpp"
#include "privmap/kernels/lane_environment.hpp"

namespace {

/// "unknown command 'x' (expected one of: inspect, roadmap, …)" when argv[1] names no
/// subcommand; CLI11 itself would only say that a subcommand is required.
std::string unknownCommand(const CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return {};
  std::string known;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    if (sub->get_name() == argv[1]) return {};
    known += (known.empty() ? "" : ", ") + sub->get_name();
  }
  return std::string("unknown command '") + argv[1] + "' (expected one of: " + known + ")";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace privmap;
  CLI::App app{"privmap: what a robot's camera sees of people while it plans"};
  app.require_subcommand(1);
  std::string command_line = "privmap";
  for (int i = 1; i < argc; ++i) command_line += std::string(" ") + argv[i];
  batch::addInspectCommand(app);
  batch::addRoadmapCommand(app);
  batch::addLabelCommand(app);
  batch::addExportCommand(app);
  batch::addViewCommand(app);
  batch::addSweepCommand(app, command_line);
  batch::addFrontCommand(app, command_line);
  batch::addAuditCommand(app, command_line);
  batch::addRunCommand(app, command_line);
  batch::addPlanCommand(app);
  batch::addStageCommand(app, command_line);
  batch::addRobotCommand(app);
  batch::addBenchCommand(app);
  batch::stopOnInterrupt();
  if (const std::string unknown = unknownCommand(app, argc, argv); !unknown.empty()) {
    std::cerr << "privmap: error: " << unknown << '\n';
    return 2;
  }
  try {
    if (const std::string lanes = kernels::laneIsaEnvironmentProblem(); !lanes.empty())
      throw InputError(lanes);
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "privmap: error: " << e.what() << " (see privmap --help)\n";
    return 2;
  } catch (const Cancelled&) {
    std::cerr << "privmap: error: interrupted; the unfinished stage wrote nothing (the same "
                 "command again resumes)\n";
    return 130;
  } catch (const InputError& e) {
    std::cerr << "privmap: error: " << e.what() << '\n';
    return 1;
  } catch (const kernels::EmbreeError& e) {
    std::cerr << "privmap: error: embree: " << e.what() << '\n';
    return 1;
  } catch (const std::filesystem::filesystem_error& e) {
    // The library's own wording ("filesystem error: cannot …: Permission denied [p]") in ours.
    std::cerr << "privmap: error: " << e.path1().string() << ": " << e.code().message() << '\n';
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << "privmap: error: out of memory (docs/limits.md lists the work sizes privmap "
                 "checks before it starts)\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "privmap: error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
