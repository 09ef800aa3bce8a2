#include "privmap/fronts/length_budgets.hpp"

#include <cmath>

#include "privmap/foundation/input_error.hpp"
#include "privmap/foundation/number_list.hpp"
#include "privmap/foundation/text_format.hpp"

namespace privmap::batch {

namespace {

[[noreturn]] void rejectBudget(const std::string& field, const std::string& text) {
  throw InputError(field + ": length budget " + text +
                   " is not allowed: it must be a finite factor greater than 1 (1.1 allows 10% "
                   "more than the shortest path)");
}

/// Whether a beats b for a planner that wants more violation (agent) or less (careful): ties
/// go to the shorter path (of equal ones the first offered stays).
bool better(const FrontPoint& a, const FrontPoint& b, bool agent) noexcept {
  if (a.violation() != b.violation()) return agent == (a.violation() > b.violation());
  if (a.length() != b.length()) return a.length() < b.length();
  return false;
}

/// The best of `points` within the limit; null when none fits.
const FrontPoint* choose(const std::vector<FrontPoint>& points, double limit, bool agent,
                         const FrontPoint* best) {
  for (const FrontPoint& p : points)
    if (p.length() <= limit && (!best || better(p, *best, agent))) best = &p;
  return best;
}

BudgetChoice describe(const FrontPoint& p, double agnostic_length, bool supported) {
  return {p.violation(), p.path.violationFraction(),
          agnostic_length > 0.0 ? p.length() / agnostic_length : 1.0, supported};
}

}  // namespace

const std::vector<double>& defaultLengthBudgets() {
  static const std::vector<double> budgets{1.05, 1.1, 1.2, 1.4};
  return budgets;
}

void requireValidLengthBudget(double budget, const std::string& field) {
  if (std::isfinite(budget) && budget > 1.0) return;
  std::string text;
  appendNumber(text, budget);
  rejectBudget(field, text);
}

std::vector<double> parseLengthBudgets(std::string_view list, const std::string& field) {
  NumberListRules rules{
      "budget",
      "budgets",
      "expected a comma-separated list of length factors such as 1.05,1.1,1.2,1.4",
      {}};
  rules.check = [&](double b, const std::string& quoted) {
    if (!(std::isfinite(b) && b > 1.0)) rejectBudget(field, quoted);
  };
  return parseNumberList(list, field, rules);
}

BudgetAnswer answerBudget(const QueryTradeOff& t, double budget) {
  BudgetAnswer a;
  const double agnostic = t.hull.agnosticPoint().length();
  a.budget = budget;
  a.length_limit = budget * agnostic;
  // The agnostic path fits every budget, so each planner finds something on the hull.
  for (const bool agent : {false, true}) {
    const FrontPoint* hull = choose(t.hull.vertices, a.length_limit, agent, nullptr);
    const FrontPoint* any = choose(t.unsupported, a.length_limit, agent, hull);
    (agent ? a.agent_by_weight : a.careful_by_weight) = describe(*hull, agnostic, true);
    (agent ? a.agent : a.careful) = describe(*any, agnostic, any == hull);
  }
  return a;
}

}  // namespace privmap::batch
