#include "study_planners.hpp"

#include <algorithm>
#include <cmath>

#include "privmap/foundation/input_error.hpp"
#include "privmap/foundation/text_format.hpp"
#include "privmap/planners/planner_registry.hpp"

namespace privmap::batch {

namespace {

using yaml::YamlNode;

std::vector<std::string> readPlanners(const YamlNode& node) {
  std::vector<std::string> names;
  for (const YamlNode& item : node.items()) {
    const std::string name = item.asString();
    if (!isKnownPlanner(name))
      item.fail("unknown planner '" + name + "' (known: " + knownPlannerList() + ")");
    if (std::find(names.begin(), names.end(), name) != names.end())
      item.fail("planner '" + name + "' is listed twice");
    names.push_back(name);
  }
  return names;
}

double readPositive(const YamlNode& node, const char* what) {
  const double v = node.asDouble();
  if (!(std::isfinite(v) && v > 0.0))
    node.fail(std::string(what) + " must be a number greater than 0, found " + node.asString());
  return v;
}

std::size_t readCount(const YamlNode& node, std::size_t most, const char* what) {
  const double v = node.asDouble();
  if (!(v >= 1.0 && v <= static_cast<double>(most) && v == std::floor(v)))
    node.fail(std::string(what) + " must be a whole number from 1 to " + std::to_string(most) +
              ", found " + node.asString());
  return static_cast<std::size_t>(v);
}

}  // namespace

std::optional<PlannerStudySettings> readStudyPlanners(const YamlNode& node, const Study& study) {
  PlannerStudySettings s;
  s.queries = std::min<std::size_t>(study.queries, 10);
  s.seed = study.seed;
  s.time_budget = 1.0;
  if (!node.isMap()) {
    if (!node.asBool()) return std::nullopt;
    return s;
  }
  node.allowOnly(
      {"agnostic", "privacy", "weights", "budget", "queries", "runs", "seed", "simplify"});
  if (const auto n = node.optional("agnostic")) s.agnostic_planners = readPlanners(*n);
  if (const auto n = node.optional("privacy")) s.privacy_planners = readPlanners(*n);
  if (s.agnostic_planners.empty() && s.privacy_planners.empty())
    node.fail("list at least one planner in agnostic or privacy");
  if (const auto n = node.optional("weights")) {
    s.weights.clear();
    for (const YamlNode& item : n->items()) {
      const double w = item.asDouble();
      if (!isValidPrivacyWeight(w))
        item.fail("privacy weight " + numberText(w) + " is not allowed: |w| must be at least 1");
      if (std::find(s.weights.begin(), s.weights.end(), w) != s.weights.end())
        item.fail("privacy weight " + numberText(w) + " is listed twice");
      s.weights.push_back(w);
    }
    if (s.weights.empty() && !s.privacy_planners.empty())
      n->fail("the privacy planners need at least one weight");
  }
  if (const auto n = node.optional("budget")) s.time_budget = readPositive(*n, "the budget (s)");
  if (const auto n = node.optional("queries"))
    s.queries = readCount(*n, study.queries, "queries (the study's first ones)");
  if (const auto n = node.optional("runs")) s.runs = readCount(*n, 1000, "runs");
  if (const auto n = node.optional("seed")) {
    const double v = n->asDouble();
    if (!(v >= 0 && v == std::floor(v) && v < 1.8e19)) n->fail("seed must be a whole number >= 0");
    s.planner_seed = static_cast<std::uint64_t>(v);
  }
  if (const auto n = node.optional("simplify")) s.simplify = n->asBool();
  return s;
}

}  // namespace privmap::batch
