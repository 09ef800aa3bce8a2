// The privmap command line: one subcommand per file (commands.hpp), each parsing its options
// and calling the library. Every failure becomes one line on stderr and a non-zero exit
// status; Ctrl-C stops a long stage cleanly (no partial output) with status 130.

#include <CLI/CLI.hpp>
#include <iostream>

#include "privmap/cli/commands.hpp"
#include "privmap/cli/interrupt.hpp"
#include "privmap/foundation/input_error.hpp"
#include "privmap/foundation/progress.hpp"
#include "privmap/kernels/embree_device.hpp"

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
  batch::addSweepCommand(app, command_line);
  batch::addFrontCommand(app, command_line);
  batch::addRunCommand(app, command_line);
  batch::addRobotCommand(app);
  batch::addBenchCommand(app);
  batch::stopOnInterrupt();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const Cancelled&) {
    std::cerr << "privmap: interrupted; nothing was written by the unfinished stage\n";
    return 130;
  } catch (const InputError& e) {
    std::cerr << "privmap: error: " << e.what() << '\n';
    return 1;
  } catch (const kernels::EmbreeError& e) {
    std::cerr << "privmap: embree error: " << e.what() << '\n';
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "privmap: error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
