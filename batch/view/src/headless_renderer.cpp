#include "privmap/view/headless_renderer.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

#include "privmap/foundation/stopwatch.hpp"

namespace privmap::view {

namespace {

namespace fs = std::filesystem;

constexpr const char* kConsoleTag = "INFO:CONSOLE";

/// A fresh folder for Chromium's profile and the raw screenshot, removed when done.
struct ScratchFolder {
  fs::path path;
  ScratchFolder() {
    std::string pattern = (fs::temp_directory_path() / "privmap-chromium-XXXXXX").string();
    if (mkdtemp(pattern.data())) path = pattern;
  }
  ~ScratchFolder() {
    std::error_code ec;
    if (!path.empty()) fs::remove_all(path, ec);
  }
};

/// The console message of a Chromium log line: `...INFO:CONSOLE:12] "text", source: ...`.
std::optional<std::string> consoleMessage(const std::string& line) {
  const auto tag = line.find(kConsoleTag);
  if (tag == std::string::npos) return std::nullopt;
  const auto open = line.find("] \"", tag);
  const auto close = line.rfind("\", source:");
  if (open == std::string::npos || close == std::string::npos || close < open + 3)
    return std::nullopt;
  return line.substr(open + 3, close - open - 3);
}

/// Runs argv with stdout discarded and stderr into `log`; kills it (and its process group)
/// after `timeout`. Returns the exit status, or -1 when it could not start or was killed. The
/// child dies with the thread that waits for it (PR_SET_PDEATHSIG), so a killed run leaves no
/// browser behind; only async-signal-safe calls run between fork and exec.
int runProcess(const std::vector<std::string>& argv, const fs::path& log, double timeout) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const int null = open("/dev/null", O_RDWR | O_CLOEXEC);
  const int err = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid == 0) {
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(127);  // the parent ended before the line above
    setpgid(0, 0);                        // its own group, so a timeout ends Chromium's helpers too
    if (null >= 0) dup2(null, 0), dup2(null, 1);
    if (err >= 0) dup2(err, 2);
    execv(args[0], args.data());
    _exit(127);
  }
  if (null >= 0) close(null);
  if (err >= 0) close(err);
  if (pid < 0) return -1;
  const auto deadline = Clock::now() + std::chrono::duration<double>(timeout);
  int status = 0;
  while (true) {
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (done < 0) return -1;
    if (Clock::now() > deadline) {
      kill(-pid, SIGKILL);
      waitpid(pid, &status, 0);
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// The file's bytes, empty when it cannot be read.
std::string bytesOf(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

ScreenProbe parseProbe(const std::string& text) {
  std::istringstream in(text.substr(std::string("privmap-view: probe ").size()));
  ScreenProbe p;
  in >> p.kind >> p.x >> p.y;
  std::getline(in >> std::ws, p.name);
  return p;
}

}  // namespace

std::optional<fs::path> findChromium() {
  const char* configured = std::getenv("PRIVMAP_CHROMIUM");
  const fs::path file = configured && *configured ? fs::path(configured) : "/usr/bin/chromium";
  return access(file.c_str(), X_OK) == 0 ? std::optional<fs::path>(file) : std::nullopt;
}

namespace {

StillResult renderStill(const fs::path& chromium, const fs::path& page, const fs::path& scratch,
                        const StillRequest& request) {
  const auto start = Clock::now();
  StillResult result;
  const fs::path shot = scratch / "shot.png", log = scratch / "console.txt";
  std::error_code ec;
  fs::remove_all(scratch / "profile", ec);
  fs::remove(shot, ec);
  std::vector<std::string> argv = {
      chromium.string(),
      "--headless",
      "--disable-gpu",
      "--use-angle=swiftshader",
      "--enable-unsafe-swiftshader",
      "--disable-quic",
      "--no-first-run",
      "--disable-background-networking",
      "--disable-component-update",
      "--disable-sync",
      "--hide-scrollbars",
      "--force-device-scale-factor=1",
      "--enable-logging=stderr",
      "--v=0",
      "--user-data-dir=" + (scratch / "profile").string(),
      "--window-size=" + std::to_string(request.width) + "," + std::to_string(request.height),
      "--screenshot=" + shot.string()};
  if (geteuid() == 0) argv.push_back("--no-sandbox");  // Chromium refuses root otherwise
  argv.push_back("file://" + fs::absolute(page).string() +
                 (request.query.empty() ? "" : "?" + request.query));
  const int status = runProcess(argv, log, request.timeout_seconds);
  result.seconds = secondsSince(start);

  std::istringstream lines(bytesOf(log));
  bool loaded = false;
  for (std::string line; std::getline(lines, line);) {
    const std::optional<std::string> message = consoleMessage(line);
    if (!message) continue;
    result.console.push_back(*message);
    if (*message == "privmap-view: ok") loaded = true;
    if (message->starts_with("privmap-view: frame ")) result.probes.clear();  // the last counts
    if (message->starts_with("privmap-view: probe ")) result.probes.push_back(parseProbe(*message));
    if (result.error.empty() &&
        (message->starts_with("privmap-view: error") || message->starts_with("Uncaught")))
      result.error = "the page failed: " + *message;
  }
  if (result.error.empty() && status != 0)
    result.error = status < 0 ? "Chromium did not finish in " +
                                    std::to_string(int(request.timeout_seconds)) + " s"
                              : "Chromium exited with status " + std::to_string(status);
  if (result.error.empty() && !loaded) result.error = "the page never reported 'privmap-view: ok'";
  if (result.error.empty()) result.png = bytesOf(shot);
  if (result.error.empty() && result.png.empty()) result.error = "Chromium wrote no screenshot";
  result.ok = result.error.empty();
  return result;
}

}  // namespace

std::vector<StillResult> renderStills(const fs::path& chromium, std::span<const PageFile> page,
                                      std::span<const StillRequest> requests) {
  std::vector<StillResult> results;
  const ScratchFolder scratch;
  if (scratch.path.empty()) {
    results.resize(requests.size());
    for (StillResult& r : results) r.error = "cannot create a temporary folder for Chromium";
    return results;
  }
  const fs::path site = scratch.path / "page";
  for (const PageFile& f : page) {
    fs::create_directories((site / f.name).parent_path());
    std::ofstream(site / f.name, std::ios::binary) << f.bytes;
  }
  // Chromium spends most of a still waiting (start-up, page load), not computing, so the stills
  // render side by side, each with its own profile folder and screenshot file.
  results.resize(requests.size());
  std::vector<std::thread> renders;
  renders.reserve(requests.size());
  for (std::size_t i = 0; i < requests.size(); ++i) {
    const fs::path own = scratch.path / ("still-" + std::to_string(i));
    fs::create_directories(own);
    renders.emplace_back(
        [&, i, own] { results[i] = renderStill(chromium, site / "index.html", own, requests[i]); });
  }
  for (std::thread& t : renders) t.join();
  return results;
}

}  // namespace privmap::view
