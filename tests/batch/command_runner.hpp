#pragma once
// Runs the privmap executable as a user would (a shell command line), for end-to-end tests.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "../test_support.hpp"

namespace privmap::test {

struct CommandRun {
  int status = -1;
  std::string out, err;
  /// stdout as JSON lines.
  std::vector<nlohmann::json> lines() const {
    std::vector<nlohmann::json> v;
    std::istringstream in(out);
    for (std::string line; std::getline(in, line);) v.push_back(nlohmann::json::parse(line));
    return v;
  }
};

/// `privmap <args>` through the shell (so args may quote), with its exit status and output.
inline CommandRun privmap(const std::string& args) {
  TempDir dir;
  const auto err_file = dir / "stderr";
  const std::string command = std::string(PRIVMAP_EXE) + " " + args + " 2>" + err_file.string();
  CommandRun run;
  FILE* pipe = ::popen(command.c_str(), "r");
  std::array<char, 4096> buffer{};
  while (std::size_t n = std::fread(buffer.data(), 1, buffer.size(), pipe))
    run.out.append(buffer.data(), n);
  run.status = WEXITSTATUS(::pclose(pipe));
  std::ifstream err(err_file);
  run.err.assign(std::istreambuf_iterator<char>(err), {});
  return run;
}

/// A failure as privmap promises it: non-zero status (`status` when given), nothing on
/// stdout, one "privmap: error: " line on stderr holding `fragment`.
inline void expectCleanFailure(const CommandRun& run, const std::string& fragment,
                               int status = -1) {
  if (status >= 0)
    EXPECT_EQ(run.status, status) << run.err;
  else
    EXPECT_NE(run.status, 0);
  EXPECT_TRUE(run.out.empty()) << run.out;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  EXPECT_EQ(run.err.rfind("privmap: error: ", 0), 0u) << run.err;
  EXPECT_NE(run.err.find(fragment), std::string::npos) << run.err;
}

}  // namespace privmap::test
