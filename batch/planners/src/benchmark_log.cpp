#include "privmap/planners/benchmark_log.hpp"

#include <charconv>
#include <sstream>

#include "privmap/foundation/input_error.hpp"

namespace privmap::batch {

namespace {

std::vector<std::string> tokens(std::string_view line) {
  std::vector<std::string> out;
  std::istringstream in{std::string(line)};
  for (std::string t; in >> t;) out.push_back(t);
  return out;
}

bool endsWith(const std::vector<std::string>& t, std::initializer_list<std::string_view> tail) {
  if (t.size() < tail.size() + 1) return false;
  std::size_t i = t.size() - tail.size();
  for (const std::string_view w : tail)
    if (t[i++] != w) return false;
  return true;
}

/// Lines of the text, read one at a time, with the line number for errors.
class Lines {
 public:
  Lines(std::string_view text, const std::string& label) : text_(text), label_(label) {}

  bool atEnd() const noexcept { return pos_ >= text_.size(); }
  std::string_view peek() const {
    if (atEnd()) return {};
    const std::size_t end = text_.find('\n', pos_);
    return text_.substr(pos_, end == std::string_view::npos ? text_.size() - pos_ : end - pos_);
  }
  std::string_view next(const char* what) {
    if (atEnd()) fail(what);
    const std::string_view line = peek();
    pos_ += line.size() + 1;
    ++number_;
    return line;
  }
  [[noreturn]] void fail(const char* what) const {
    throw InputError(label_ + ": line " + std::to_string(number_ + 1) + ": expected " + what);
  }
  /// The leading count of a line "<n> <words…>" whose tokens end with `tail`.
  long long count(std::initializer_list<std::string_view> tail, const char* what) {
    const auto t = tokens(next(what));
    if (!endsWith(t, tail)) failPrevious(what);
    return number(t[0], what);
  }
  double real(std::initializer_list<std::string_view> tail, const char* what) {
    const auto t = tokens(next(what));
    if (!endsWith(t, tail)) failPrevious(what);
    try {
      std::size_t used = 0;
      const double v = std::stod(t[0], &used);
      if (used == t[0].size()) return v;
    } catch (const std::exception&) {
    }
    failPrevious(what);
  }
  std::string multiline(const char* what) {
    if (next(what).substr(0, 4) != "<<<|") failPrevious(what);
    std::string value;
    for (;;) {
      const std::string_view line = next("the end of a block, |>>>");
      if (line.substr(0, 4) == "|>>>") return value;
      value.append(line);
      value += '\n';
    }
  }
  long long number(const std::string& t, const char* what) const {
    long long v = 0;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    if (r.ec != std::errc() || r.ptr != t.data() + t.size() || v < 0) failPrevious(what);
    return v;
  }
  [[noreturn]] void failPrevious(const char* what) const {
    throw InputError(label_ + ": line " + std::to_string(number_) + ": expected " + what);
  }

 private:
  std::string_view text_;
  const std::string& label_;
  std::size_t pos_ = 0, number_ = 0;
};

/// n lines "<name> = <value>" into `out`.
void readAssignments(Lines& in, long long n, std::map<std::string, std::string>& out) {
  for (long long i = 0; i < n; ++i) {
    const std::string_view line = in.next("'<name> = <value>'");
    const std::size_t eq = line.find(" = ");
    if (eq == std::string_view::npos) in.failPrevious("'<name> = <value>'");
    out[std::string(line.substr(0, eq))] = std::string(line.substr(eq + 3));
  }
}

void readPlanner(Lines& in, BenchmarkLogPlanner& p) {
  p.name = std::string(in.next("a planner name"));
  readAssignments(in, in.count({"common", "properties"}, "'<n> common properties'"), p.common);
  const long long properties =
      in.count({"properties", "for", "each", "run"}, "'<n> properties for each run'");
  for (long long i = 0; i < properties; ++i) {
    const auto t = tokens(in.next("a property name"));
    if (t.size() < 2) in.failPrevious("'<property name> <TYPE>'");
    std::string name;
    for (const std::string& w : t) name += (name.empty() ? "" : " ") + w;
    p.properties.push_back(name);
  }
  const long long runs = in.count({"runs"}, "'<n> runs'");
  for (long long r = 0; r < runs; ++r) {
    std::string_view line = in.next("a run's values");
    std::vector<std::string> values;
    for (std::size_t sep; (sep = line.find("; ")) != std::string_view::npos;) {
      values.emplace_back(line.substr(0, sep));
      line.remove_prefix(sep + 2);
    }
    if (values.size() != p.properties.size() || !line.empty())
      in.failPrevious("one value followed by '; ' per property");
    p.runs.push_back(std::move(values));
  }
  std::string_view end = in.next("'.' or progress properties");
  if (end != ".") {
    const auto t = tokens(end);
    if (!endsWith(t, {"progress", "properties", "for", "each", "run"}))
      in.failPrevious("'.' or '<n> progress properties for each run'");
    const long long n = in.number(t[0], "a progress property count");
    for (long long i = 0; i < n; ++i)
      p.progress_properties.emplace_back(in.next("a progress property name"));
    const long long progress_runs = in.count({"runs"}, "'<n> runs' of progress data");
    for (long long r = 0; r < progress_runs; ++r)
      p.progress_runs.emplace_back(in.next("a run's progress data"));
    if (in.next("'.'") != ".") in.failPrevious("'.' after a planner");
  }
}

}  // namespace

std::string BenchmarkLogPlanner::value(std::size_t run, std::string_view property) const {
  if (run >= runs.size()) return {};
  for (std::size_t i = 0; i < properties.size(); ++i)
    if (properties[i] == property) return runs[run][i];
  return {};
}

BenchmarkLog parseBenchmarkLog(std::string_view text, const std::string& label) {
  Lines in(text, label);
  BenchmarkLog log;
  {
    const auto t = tokens(in.peek());
    if (t.size() >= 2 && t[1] == "version") {  // Debian's OMPL 1.5.2 writes "OMPL version "
      log.version = t.size() > 2 ? t[0] + " " + t.back() : t[0];
      in.next("a version line");
    }
  }
  {
    const auto t = tokens(in.next("'Experiment <name>'"));
    if (t.size() < 2 || t[0] != "Experiment") in.failPrevious("'Experiment <name>'");
    log.experiment = t.back();
  }
  if (endsWith(tokens(in.peek()), {"experiment", "properties"})) {
    const long long n = in.count({"experiment", "properties"}, "'<n> experiment properties'");
    readAssignments(in, n, log.experiment_properties);
  }
  {
    const auto t = tokens(in.next("'Running on <host>'"));
    if (t.size() < 3 || t[0] != "Running") in.failPrevious("'Running on <host>'");
    log.host = t.back();
  }
  {
    const std::string_view line = in.next("'Starting at <date>'");
    if (line.substr(0, 12) != "Starting at ") in.failPrevious("'Starting at <date>'");
    log.date = std::string(line.substr(12));
  }
  log.setup = in.multiline("the setup block '<<<|'");
  if (in.peek().substr(0, 4) == "<<<|") log.cpu = in.multiline("the CPU block");
  {
    const auto t = tokens(in.next("'<seed> is the random seed'"));
    if (!endsWith(t, {"random", "seed"})) in.failPrevious("'<seed> is the random seed'");
    log.seed = t[0];
  }
  log.time_limit = in.real({"seconds", "per", "run"}, "'<t> seconds per run'");
  log.memory_limit = in.real({"MB", "per", "run"}, "'<m> MB per run'");
  if (endsWith(tokens(in.peek()), {"runs", "per", "planner"}))
    log.run_count = in.count({"runs", "per", "planner"}, "'<r> runs per planner'");
  log.total_time = in.real({"collect", "the", "data"}, "'<t> seconds spent to collect the data'");
  {
    const auto t = tokens(in.peek());
    if (t.size() >= 2 && t[t.size() - 2] == "enum") {
      in.next("an enum count");
      const long long n = in.number(t[0], "an enum count");
      for (long long i = 0; i < n; ++i) log.enums.emplace_back(in.next("an enum line"));
    }
  }
  const long long planners = in.count({"planners"}, "'<p> planners'");
  if (planners > static_cast<long long>(text.size()))
    in.failPrevious("a planner count the file can hold");
  log.planners.resize(static_cast<std::size_t>(planners));
  for (BenchmarkLogPlanner& p : log.planners) readPlanner(in, p);
  return log;
}

}  // namespace privmap::batch
