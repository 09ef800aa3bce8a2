// run_experiment(): `privmap run` from Python.

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <fstream>
#include <optional>
#include <sstream>

#include "bindings.hpp"
#include "interruptible_call.hpp"
#include "json_objects.hpp"
#include "privmap/experiment/run_command.hpp"

namespace py = pybind11;

namespace privmap::python {

namespace {

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

py::dict runExperiment(const std::filesystem::path& experiment,
                       std::optional<std::filesystem::path> output, std::size_t threads,
                       bool plots) {
  batch::RunOptions options;
  options.experiment = experiment;
  options.output = output.value_or(std::filesystem::path());
  options.threads = threads;
  options.plots = plots;
  options.command = "privmap.run_experiment(" + experiment.string() + ")";
  std::ostringstream out, log;
  const batch::RunSummary summary = callInterruptibly(
      [&](const Progress& p) {
        options.cancelled = p.cancelled;
        return batch::runExperiment(options, out, log);
      },
      py::none());
  py::dict result;
  result["studies"] = summary.studies;
  result["stages_run"] = summary.stages_run;
  result["stages_cached"] = summary.stages_cached;
  result["seconds"] = summary.seconds;
  result["report"] = summary.report;
  result["log"] = lines(log.str() + out.str());
  std::ifstream run_json(summary.report.parent_path() / "run.json");
  std::stringstream text;
  text << run_json.rdbuf();
  result["run"] = run_json ? toPython(nlohmann::json::parse(text.str())) : py::none();
  return result;
}

}  // namespace

void bindExperiment(py::module_& m) {
  m.def("run_experiment", &runExperiment, py::arg("experiment"), py::kw_only(),
        py::arg("output") = py::none(), py::arg("threads") = 0, py::arg("plots") = true,
        "Runs every stage of an experiment file as `privmap run` does (cached by the hashes of "
        "their inputs; output defaults to out/<experiment name>). Returns {'studies', "
        "'stages_run', 'stages_cached', 'seconds', 'report', 'log': the stage lines, 'run': "
        "run.json}. Releases the GIL; Ctrl-C stops it (KeyboardInterrupt) and a rerun resumes.");
}

}  // namespace privmap::python
