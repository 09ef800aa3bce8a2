#pragma once
// Budget questions on a query's front: allowed at most b × the agnostic (shortest) length,
// how little can a careful planner be seen, and how much can a double agent see?
//
// Both choose among the front's paths (hull vertices and, with the full front, the paths no
// weight finds): the careful planner the least violation V within the budget, the double
// agent the most; ties go to the shorter path, then to a hull vertex. Every path a planner
// could prefer while it still pays for every metre, seen or not, is on the front (a path off
// it has another with no more violation and no more unseen length). The same questions on the
// hull alone say what tuning the weight can reach.

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "privmap/fronts/trade_offs.hpp"

namespace privmap::batch {

/// The budgets asked by default: ×1.05, ×1.1, ×1.2 and ×1.4 the agnostic length.
const std::vector<double>& defaultLengthBudgets();

/// Throws InputError "<field>: length budget <b> is not allowed: …" unless b is finite and > 1.
void requireValidLengthBudget(double budget, const std::string& field);

/// "1.05,1.1,1.2,1.4" as budgets; InputError naming `field` for a bad list (number_list.hpp)
/// or a budget ≤ 1.
std::vector<double> parseLengthBudgets(std::string_view list, const std::string& field);

/// One planner's choice within a budget.
struct BudgetChoice {
  double violation = 0.0;           ///< V of the chosen path
  double violation_fraction = 0.0;  ///< V / L
  double length_ratio = 0.0;        ///< L / the agnostic length
  bool supported = false;           ///< the path is a hull vertex (some weight finds it)
};

struct BudgetAnswer {
  double budget = 0.0;                              ///< b
  double length_limit = 0.0;                        ///< b × the agnostic length
  BudgetChoice careful, agent;                      ///< among the front's paths
  BudgetChoice careful_by_weight, agent_by_weight;  ///< among the hull's vertices only
};

/// The answers for one solved query (precondition: t.hull.solved).
BudgetAnswer answerBudget(const QueryTradeOff& t, double budget);

}  // namespace privmap::batch
