#include "privmap/experiment/python_scripts.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <mutex>

extern char** environ;

namespace privmap::batch {

namespace {

/// Runs argv[0] with argv, stdout to /dev/null when quiet_stdout (and stderr with quiet_all).
int spawnAndWait(const std::vector<std::string>& argv, bool quiet_stdout, bool quiet_all) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (quiet_stdout || quiet_all)
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  if (quiet_all)
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int started = ::posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (started != 0) return 127;
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

}  // namespace

std::filesystem::path scriptsDirectory() {
  if (const char* env = std::getenv("PRIVMAP_SCRIPTS_DIR"); env && *env) return env;
  return PRIVMAP_SCRIPTS_DIR;
}

std::filesystem::path pythonInterpreter() {
  if (const char* env = std::getenv("PRIVMAP_PYTHON"); env && *env) return env;
  return "/usr/bin/python3";
}

bool plottingAvailable() {
  static std::once_flag once;
  static bool available = false;
  std::call_once(once, [] {
    available = ::access(pythonInterpreter().c_str(), X_OK) == 0 &&
                spawnAndWait({pythonInterpreter().string(), "-c", "import matplotlib, pandas"},
                             true, true) == 0;
  });
  return available;
}

int runPythonScript(const std::string& script, const std::vector<std::string>& args,
                    bool quiet_stdout) {
  std::vector<std::string> argv{pythonInterpreter().string(),
                                (scriptsDirectory() / script).string()};
  argv.insert(argv.end(), args.begin(), args.end());
  return spawnAndWait(argv, quiet_stdout, false);
}

}  // namespace privmap::batch
