#include "privmap/experiment/python_scripts.hpp"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <mutex>

extern char** environ;

namespace privmap::batch {

namespace {

/// Opens /dev/null onto `fd` in a forked child (async-signal-safe calls only).
void silence(int fd) {
  const int null = ::open("/dev/null", O_WRONLY);
  if (null >= 0) ::dup2(null, fd);
}

/// Runs argv[0] with argv, stdout to /dev/null when quiet_stdout (and stderr with quiet_all).
/// The child dies with the thread that waits for it (PR_SET_PDEATHSIG), so a killed run never
/// leaves plot processes running: the thread blocks in waitpid until the child ends, so the
/// signal can only come from the whole process ending.
int spawnAndWait(const std::vector<std::string>& argv, bool quiet_stdout, bool quiet_all) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) return 127;
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);  // the parent ended before the line above
    if (quiet_stdout || quiet_all) silence(STDOUT_FILENO);
    if (quiet_all) silence(STDERR_FILENO);
    ::execve(args[0], args.data(), environ);
    ::_exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return 128;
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
