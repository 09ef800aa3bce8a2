#pragma once
// Running the project's Python scripts (plots) on Debian's interpreter, /usr/bin/python3, the
// one scripts/setup installs matplotlib and pandas for.

#include <filesystem>
#include <string>
#include <vector>

namespace privmap::batch {

/// $PRIVMAP_SCRIPTS_DIR if set, else the source tree's scripts/ folder fixed at build time.
std::filesystem::path scriptsDirectory();

/// /usr/bin/python3 ($PRIVMAP_PYTHON if set).
std::filesystem::path pythonInterpreter();

/// Whether the interpreter exists and imports matplotlib and pandas (checked once).
bool plottingAvailable();

/// Runs the interpreter on scripts/<script> with `args` (no shell), its output on this
/// process's stdout/stderr unless `quiet_stdout`. Returns the exit status (127 when it could
/// not start).
int runPythonScript(const std::string& script, const std::vector<std::string>& args,
                    bool quiet_stdout = false);

}  // namespace privmap::batch
