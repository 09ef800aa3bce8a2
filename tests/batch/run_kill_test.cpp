// `privmap run` killed with SIGKILL at several points of a miniature experiment (no chance to
// clean up), then rerun with the same command: it finishes only what is missing, leaves no
// temporaries, and its results are byte-identical to an uninterrupted run's. Also: a second
// run into a folder that a live run holds is refused, and plot processes die with privmap.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "../test_support.hpp"
#include "command_runner.hpp"
#include "privmap/experiment/python_scripts.hpp"
#include "privmap/scenes/data_dir.hpp"

extern char** environ;

namespace privmap::batch {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

/// Two weight studies on the tiny scene and a crowd study on the work floor.
fs::path writeExperiment(const test::TempDir& dir) {
  dir.write("tiny.yaml", test::readAll(test::testData() / "tiny_scene.yaml"));
  for (const char* f : {"two_link.yaml", "two_link.urdf"}) fs::copy(test::testData() / f, dir / f);
  return dir.write("mini.yaml",
                   "name: mini\n"
                   "defaults: {queries: 30, roadmap: {vertices: 300}}\n"
                   "studies:\n"
                   "  - {name: arm_cone, scene: tiny.yaml, group: arm, labels: {model: analytic}}\n"
                   "  - {name: arm_rays, scene: tiny.yaml, group: arm, weights: [1, 5, -5]}\n"
                   "  - name: floor\n"
                   "    scene: " +
                       (scenes::dataDirectory() / "workfloor.yaml").string() +
                       "\n"
                       "    group: base_head\n"
                       "    weights: [1, 10]\n"
                       "    queries: 3\n"
                       "    roadmap: {vertices: 80}\n"
                       "    crowd: {sizes: [1, 4], seeds: 1, region: {x: [-3, 3], y: [-2, 2]}}\n");
}

/// Starts `privmap <args>` with stdout and stderr discarded; returns its pid.
pid_t start(const std::vector<std::string>& args) {
  std::vector<std::string> argv{PRIVMAP_EXE};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> c_argv;
  for (auto& a : argv) c_argv.push_back(a.data());
  c_argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  EXPECT_EQ(::posix_spawn(&pid, c_argv[0], &actions, nullptr, c_argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

/// Exit status of a finished child; -signal when a signal ended it.
int wait(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

/// True when some entry under `folder` satisfies `pred`.
bool anyEntry(const fs::path& folder, const std::function<bool(const fs::path&)>& pred) {
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(folder, ec); !ec && it != decltype(it)(); ++it)
    if (pred(it->path())) return true;
  return false;
}

bool named(const fs::path& p, const std::string& part) {
  return p.filename().string().find(part) != std::string::npos;
}

/// The run's results: every study's tables (instances.csv holds timings, so not it) and the
/// cached roadmaps and labels, by path.
std::map<std::string, std::string> results(const fs::path& root) {
  std::map<std::string, std::string> files;
  for (const char* study : {"arm_cone", "arm_rays", "floor"})
    for (const char* table : {"runs.csv", "summary.json"})
      if (fs::exists(root / "studies" / study / table))
        files[std::string(study) + "/" + table] = test::readAll(root / "studies" / study / table);
  for (const char* cache : {"cache/roadmaps", "cache/labels"})
    for (const auto& e : fs::directory_iterator(root / cache))
      files[e.path().filename().string()] = test::readAll(e.path());
  return files;
}

/// A moment of the run, seen from outside in its folder.
struct KillPoint {
  const char* name;
  std::function<bool(const fs::path&)> reached;
};

TEST(RunKill, KilledAtAnyPointTheSameCommandFinishesWithTheSameBytes) {
  test::TempDir dir;
  const fs::path experiment = writeExperiment(dir);
  const fs::path clean = dir / "clean";
  ASSERT_EQ(wait(start({"run", experiment.string(), "-o", clean.string(), "--no-plots"})), 0);
  const auto expected = results(clean);
  ASSERT_EQ(expected.size(), 3u * 2u + 2u + 2u);  // 3 studies' tables, 2 roadmaps, 2 labels

  const std::vector<KillPoint> points{
      {"claimed", [](const fs::path& r) { return fs::exists(r / ".privmap-run"); }},
      {"roadmap written",
       [](const fs::path& r) {
         return anyEntry(r / "cache/roadmaps", [](auto&) { return true; });
       }},
      {"labels written",
       [](const fs::path& r) { return anyEntry(r / "cache/labels", [](auto&) { return true; }); }},
      {"sweep half-written",
       [](const fs::path& r) {
         return anyEntry(r / "cache", [](const fs::path& p) { return named(p, ".partial-"); });
       }},
      {"a sweep committed",
       [](const fs::path& r) {
         return anyEntry(r / "cache/sweeps",
                         [](const fs::path& p) { return named(p, "runs.csv"); });
       }},
  };
  for (const KillPoint& point : points) {
    SCOPED_TRACE(point.name);
    const fs::path out = dir / (std::string("killed_") + std::to_string(&point - &points[0]));
    const std::vector<std::string> command{"run", experiment.string(), "-o", out.string(),
                                           "--no-plots"};
    const pid_t pid = start(command);
    const auto deadline = Clock::now() + std::chrono::seconds(60);
    while (!point.reached(out) && Clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    ::kill(pid, SIGKILL);
    EXPECT_EQ(wait(pid), -SIGKILL) << "the run ended before it was killed";
    EXPECT_FALSE(fs::exists(out / "run.json")) << "the run finished before it was killed";
    EXPECT_EQ(wait(start(command)), 0) << "the same command again finishes the run";
    const auto resumed = results(out);
    EXPECT_EQ(resumed.size(), expected.size());
    for (const auto& [name, bytes] : expected)
      EXPECT_TRUE(resumed.count(name) && resumed.at(name) == bytes) << name << " differs";
    EXPECT_TRUE(fs::exists(out / "run.json"));
    EXPECT_FALSE(anyEntry(out,
                          [](const fs::path& p) {
                            return named(p, ".partial-") ||
                                   (p.filename().string()[0] == '.' && !named(p, "privmap-run"));
                          }))
        << "no temporaries left in " << out;
  }
}

TEST(RunKill, ASecondRunIntoAFolderALiveRunHoldsIsRefused) {
  test::TempDir dir;
  const fs::path experiment = writeExperiment(dir);
  const fs::path out = dir / "out";
  const pid_t first = start({"run", experiment.string(), "-o", out.string(), "--no-plots"});
  while (!fs::exists(out / ".privmap-run"))
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  const test::CommandRun second =
      test::privmap("run " + experiment.string() + " -o " + out.string() + " --no-plots");
  const bool first_still_running = ::waitpid(first, nullptr, WNOHANG) == 0;
  if (first_still_running)
    test::expectCleanFailure(second, "another privmap run is writing into this folder", 1);
  EXPECT_EQ(wait(first), 0);
  EXPECT_TRUE(fs::exists(out / "run.json"));
}

/// True while `pid` names a live (not zombie) process.
bool alive(pid_t pid) {
  const std::string stat = test::readAll("/proc/" + std::to_string(pid) + "/stat");
  if (stat.empty()) return false;
  const std::size_t close = stat.rfind(')');
  return close != std::string::npos && close + 2 < stat.size() && stat[close + 2] != 'Z';
}

TEST(RunKill, PlotProcessesDieWithPrivmap) {
  if (!plottingAvailable()) GTEST_SKIP() << "no Python with matplotlib and pandas";
  test::TempDir dir;
  const fs::path experiment = writeExperiment(dir);
  // A stand-in for the process that draws every figure: it records its pid and hangs, as a
  // stuck plot would.
  const fs::path pid_file = dir / "plot.pid";
  dir.write("scripts/plot_batch.py", "import os, time\nopen('" + pid_file.string() +
                                         "', 'w').write(str(os.getpid()))\n"
                                         "time.sleep(120)\n");
  ::setenv("PRIVMAP_SCRIPTS_DIR", (dir / "scripts").c_str(), 1);
  const pid_t run = start({"run", experiment.string(), "-o", (dir / "out").string()});
  ::unsetenv("PRIVMAP_SCRIPTS_DIR");
  // The figures come after the roadmap, labels and sweep, which take minutes on a loaded machine.
  const auto deadline = Clock::now() + std::chrono::seconds(600);
  while (test::readAll(pid_file).empty() && Clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_FALSE(test::readAll(pid_file).empty()) << "the run never started its figures";
  const pid_t plot = std::stoi(test::readAll(pid_file));
  ASSERT_TRUE(alive(plot));
  ::kill(run, SIGKILL);
  wait(run);
  const auto gone = Clock::now() + std::chrono::seconds(5);
  while (alive(plot) && Clock::now() < gone)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_FALSE(alive(plot)) << "plot process " << plot << " outlived privmap";
  if (alive(plot)) ::kill(plot, SIGKILL);
}

}  // namespace
}  // namespace privmap::batch
