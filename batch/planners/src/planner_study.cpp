#include "privmap/planners/planner_study.hpp"

#include <ompl/base/ScopedState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateProjections.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>

#include <exception>
#include <limits>
#include <memory>
#include <sstream>

#include "ompl_seeding.hpp"
#include "privmap/foundation/stopwatch.hpp"
#include "privmap/foundation/text_format.hpp"
#include "privmap/fronts/trade_offs.hpp"
#include "privmap/labels/privacy_objective.hpp"
#include "privmap/planners/front_gap.hpp"
#include "privmap/planners/planner_registry.hpp"
#include "privmap/roadmap/ompl_adapters.hpp"
#include "privmap/roadmap/state_space.hpp"
#include "privmap/sweep/sweep.hpp"

namespace privmap::batch {

namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace ot = ompl::tools;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Thrown from Benchmark's events to leave Benchmark::benchmark, which swallows
/// std::runtime_error (privmap's InputError and Cancelled among them) and prints it.
struct StopBenchmark {};

/// A region name as one token of an OMPL property name: letters, digits and '_' only.
std::string propertyToken(const std::string& name) {
  std::string out = name;
  for (char& c : out) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
    if (!keep) c = '_';
  }
  return out.empty() ? "_" : out;
}

std::vector<std::vector<double>> pathStates(const og::PathGeometric& path, std::size_t dimension) {
  std::vector<std::vector<double>> out;
  for (std::size_t i = 0; i < path.getStateCount(); ++i) {
    const std::span<const double> q = roadmap::omplValues(path.getState(i), dimension);
    out.emplace_back(q.begin(), q.end());
  }
  return out;
}

/// OMPL 1.5.2's default projection of a real-vector space of dimension ≤ 2, the identity
/// projection, copies `dimension × sizeof(double)` values (a byte count used as a length):
/// Debian's build, which keeps Eigen's assertions, aborts in the first planner that projects
/// (KPIECE1), others read past the state. An orthogonal projection on every axis is the same
/// map, done right. Its cell sizes are given (the default's, a twentieth of each side), which
/// makes it "user configured": the space's set-up keeps it instead of registering the identity
/// again. The space information is set up again so that the parameters it lists (which
/// Benchmark reads) are the new projection's, not the replaced one's, which no longer exists.
void replaceIdentityProjection(const ob::SpaceInformationPtr& si) {
  const auto space = si->getStateSpace();
  const unsigned int d = space->getDimension();
  if (d > 2) return;  // a random linear projection, which is correct
  const ob::RealVectorBounds& bounds = space->as<ob::RealVectorStateSpace>()->getBounds();
  std::vector<unsigned int> axes;
  std::vector<double> cells;
  for (unsigned int i = 0; i < d; ++i) {
    axes.push_back(i);
    cells.push_back((bounds.high[i] - bounds.low[i]) / 20.0);
  }
  space->registerDefaultProjection(
      std::make_shared<ob::RealVectorOrthogonalProjectionEvaluator>(space, cells, axes));
  si->setup();
}

/// What every experiment of a study shares.
struct StudyContext {
  const PlannerStudyInputs& inputs;
  const PlannerStudySettings& settings;
  const Progress& progress;
  const roadmap::GroupStateSpace& space;
  PlannerStudyResult& result;
  EdgeLabeller::Workspace labeller_ws, cone_ws;
};

/// Measures a finished run (the SimpleSetup's solution) into `out` and the run's properties.
void measureRun(StudyContext& c, og::SimpleSetup& setup, ot::Benchmark::RunProperties& props,
                PlannerRun& out) {
  const auto time = props.find("time REAL");
  if (time != props.end()) out.time = std::stod(time->second);
  const auto solved = props.find("solved BOOLEAN");
  out.solved = solved != props.end() && solved->second == "1";
  out.length_ratio = out.front_gap = kNaN;
  if (!out.solved) return;
  out.path = pathStates(setup.getSolutionPath(), c.space.dimension());
  const std::size_t regions = c.inputs.regions.size();
  out.privacy = measurePathPrivacy(out.path, c.inputs.labeller, regions, c.labeller_ws);
  out.cone = measurePathPrivacy(out.path, c.inputs.cone, regions, c.cone_ws);
  const QueryHull& hull = c.result.hulls[out.query];
  out.length_ratio = out.privacy.length / c.result.agnosticLength(out.query);
  out.front_gap = frontGap(hull, out.privacy.length, out.privacy.violation);

  const auto put = [&](const std::string& name, double v) {
    if (std::isfinite(v)) props["privacy " + name + " REAL"] = numberText(v);
  };
  put("length", out.privacy.length);
  put("length ratio", out.length_ratio);
  put("violation", out.privacy.violation);
  put("violation fraction", out.privacy.violationFraction());
  put("violation fraction cone", out.cone.violationFraction());
  put("exposure", out.privacy.exposure);
  put("front gap", out.front_gap);
  for (std::size_t r = 0; r < regions; ++r)
    put("seen length " + propertyToken(c.inputs.regions[r]), out.privacy.seen[r]);
}

/// One Benchmark experiment: the objective's planners on one query.
void runExperiment(StudyContext& c, std::size_t objective_index, std::size_t query_index) {
  const PlannerObjective& objective = c.result.objectives[objective_index];
  const std::vector<std::string>& planners = c.result.plannersOf(objective);
  const SweepQuery& query = c.inputs.queries[query_index];
  const std::uint64_t seed = c.settings.planner_seed;
  const roadmap::ConfigurationChecker& checker = c.inputs.labeller.checker();

  detail::reseedOmpl(detail::deriveSeed(seed, {objective_index, query_index}));
  const ob::SpaceInformationPtr si =
      roadmap::makeOmplSpaceInformation(c.space, checker, c.inputs.motion_resolution);
  replaceIdentityProjection(si);
  og::SimpleSetup setup(si);
  ob::ScopedState<> start(si), goal(si);
  for (std::size_t i = 0; i < c.space.dimension(); ++i) {
    start[i] = query.start.q[i];
    goal[i] = query.goal.q[i];
  }
  setup.setStartAndGoalStates(start, goal);
  ob::OptimizationObjectivePtr cost;
  if (objective.privacy)
    cost = std::make_shared<PrivacyObjective>(si, c.inputs.labeller, objective.weight);
  else
    cost = std::make_shared<ob::PathLengthOptimizationObjective>(si);
  // No cost is good enough (path length's own default): optimising planners use their budget.
  cost->setCostThreshold(ob::Cost(0.0));
  setup.setOptimizationObjective(cost);

  const std::string name = "privmap_" + objective.name() + "_q" + std::to_string(query_index);
  ot::Benchmark benchmark(setup, name);
  benchmark.addExperimentParameter("query", "INTEGER", std::to_string(query_index));
  benchmark.addExperimentParameter("privacy_weight", "REAL", numberText(objective.weight));
  benchmark.addExperimentParameter("seed", "INTEGER", std::to_string(seed));
  {
    const detail::QuietOmpl quiet;
    for (std::size_t p = 0; p < planners.size(); ++p) {
      detail::reseedOmpl(detail::deriveSeed(seed, {objective_index, query_index, p}));
      const ob::PlannerPtr planner = plannerAllocator(planners[p], "planners")(si);
      if (p == 0) setup.setPlanner(planner);  // or SimpleSetup would make a default one
      benchmark.addPlanner(planner);
    }
  }

  const std::size_t runs = c.settings.runs;
  std::size_t solve = 0;  // the current run: planner solve / runs, run solve % runs
  bool cancelled = false;
  std::exception_ptr failure;
  benchmark.setPreRunEvent([&](const ob::PlannerPtr&) {
    try {
      c.progress.throwIfCancelled();
    } catch (const Cancelled&) {
      cancelled = true;
      throw StopBenchmark{};
    }
    detail::reseedOmpl(
        detail::deriveSeed(seed, {objective_index, query_index, solve / runs, solve % runs, 1}));
  });
  benchmark.setPostRunEvent([&](const ob::PlannerPtr&, ot::Benchmark::RunProperties& props) {
    try {
      PlannerRun run;
      run.planner = planners[solve / runs];
      run.objective = objective_index;
      run.query = query_index;
      run.run = solve % runs;
      measureRun(c, setup, props, run);
      c.result.runs.push_back(std::move(run));
      c.progress.step();
      ++solve;
    } catch (...) {
      failure = std::current_exception();
      throw StopBenchmark{};
    }
  });

  ot::Benchmark::Request request(c.settings.time_budget, c.settings.memory_limit,
                                 static_cast<unsigned>(runs));
  request.displayProgress = false;
  request.saveConsoleOutput = false;
  request.simplify = c.settings.simplify;
  try {
    // Benchmark turns OMPL's messages off only after it configured the planners, and back on
    // only when it ends: quiet throughout, and the caller's handler back after a StopBenchmark.
    const detail::QuietOmpl quiet;
    benchmark.benchmark(request);
  } catch (const StopBenchmark&) {
    if (failure) std::rethrow_exception(failure);
    if (cancelled) throw Cancelled();
    throw;
  }
  if (solve != planners.size() * runs)
    throw std::runtime_error(name + ": OMPL's Benchmark recorded " + std::to_string(solve) +
                             " of " + std::to_string(planners.size() * runs) + " runs");
  std::ostringstream log;
  benchmark.saveResultsToStream(log);
  c.result.logs.push_back(
      {objective.name() + "_q" + std::to_string(query_index) + ".log", log.str()});
}

}  // namespace

std::string PlannerObjective::name() const {
  return privacy ? "privacy_w" + numberText(weight) : std::string("length");
}

double PlannerStudyResult::agnosticLength(std::size_t query) const noexcept {
  const QueryHull& hull = hulls[query];
  return hull.solved ? hull.agnosticPoint().length() : kNaN;
}

const std::vector<std::string>& PlannerStudyResult::plannersOf(
    const PlannerObjective& objective) const noexcept {
  return objective.privacy ? settings.privacy_planners : settings.agnostic_planners;
}

PlannerStudyResult runPlannerStudy(const PlannerStudyInputs& inputs,
                                   const PlannerStudySettings& settings, const Progress& progress) {
  requireValidPlannerStudySettings(settings);
  const auto start = Clock::now();
  PlannerStudyResult result;
  result.settings = settings;
  result.regions = inputs.regions;
  result.camera = inputs.camera;
  if (!settings.agnostic_planners.empty()) result.objectives.push_back({false, 1.0});
  if (!settings.privacy_planners.empty())
    for (const double w : settings.weights) result.objectives.push_back({true, w});

  // The roadmap's answers for the same queries: every hull in the labels' model.
  const EdgeMeasures edges(inputs.graph, inputs.labels, inputs.labeller.bundleRays());
  TradeOffResult trade_offs =
      computeTradeOffs(inputs.graph, edges, inputs.regions.size(), inputs.queries,
                       {false, settings.threads}, inputs.labels.blocked, {});
  for (QueryTradeOff& t : trade_offs.queries) result.hulls.push_back(std::move(t.hull));

  const roadmap::ConfigurationChecker& checker = inputs.labeller.checker();
  const roadmap::GroupStateSpace space =
      roadmap::GroupStateSpace::fromGroup(checker.robot(), checker.group());
  StudyContext context{inputs,
                       settings,
                       progress,
                       space,
                       result,
                       inputs.labeller.makeWorkspace(),
                       inputs.cone.makeWorkspace()};
  std::size_t solves = 0;
  for (const PlannerObjective& o : result.objectives) solves += result.plannersOf(o).size();
  progress.start("planner solves", solves * settings.runs * inputs.queries.size());
  for (std::size_t o = 0; o < result.objectives.size(); ++o)
    for (std::size_t q = 0; q < inputs.queries.size(); ++q) {
      progress.throwIfCancelled();
      runExperiment(context, o, q);
    }
  progress.finish();
  result.seconds = secondsSince(start);
  return result;
}

}  // namespace privmap::batch
