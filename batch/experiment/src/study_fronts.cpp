#include "study_fronts.hpp"

#include <algorithm>
#include <cmath>

#include "privmap/foundation/input_error.hpp"
#include "privmap/foundation/text_format.hpp"

namespace privmap::batch {

namespace {

using yaml::YamlNode;

bool readTrueOrFalse(const YamlNode& node) {
  if (!node.isSequence()) try {
      return node.asBool();
    } catch (const InputError&) {
      node.fail("expected true or false, or {full: …, budgets: […]}, found '" + node.asString() +
                "'");
    }
  node.fail("expected true or false, or {full: …, budgets: […]}");
}

std::vector<double> readBudgets(const YamlNode& node) {
  const std::vector<YamlNode> items = node.items();
  if (items.empty()) node.fail("list at least one length budget, e.g. [1.05, 1.1, 1.2, 1.4]");
  std::vector<double> budgets;
  for (const YamlNode& item : items) {
    const double b = item.asDouble();
    std::string text;
    appendNumber(text, b);
    if (!(b > 1.0))
      item.fail("length budget " + text +
                " is not allowed: it must be a factor greater than 1 (1.1 allows 10% more than "
                "the shortest path)");
    if (std::find(budgets.begin(), budgets.end(), b) != budgets.end())
      item.fail("length budget " + text + " is listed twice");
    budgets.push_back(b);
  }
  return budgets;
}

}  // namespace

std::optional<StudyFronts> readStudyFronts(const YamlNode& node) {
  if (!node.isMap()) {
    if (!readTrueOrFalse(node)) return std::nullopt;
    return StudyFronts{};
  }
  node.allowOnly({"full", "budgets"});
  StudyFronts fronts;
  if (const auto full = node.optional("full")) fronts.full = readTrueOrFalse(*full);
  if (const auto budgets = node.optional("budgets")) {
    if (!fronts.full) budgets->fail("budgets are answered on the full front: add full: true");
    fronts.budgets = readBudgets(*budgets);
  }
  return fronts;
}

}  // namespace privmap::batch
