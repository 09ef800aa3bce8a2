#include "privmap/foundation/setting_check.hpp"

#include <cmath>

#include "privmap/foundation/input_error.hpp"
#include "privmap/foundation/text_format.hpp"

namespace privmap {

namespace {

/// A count as people write it: "200000", not "2e+05" (shortest text beyond 15 digits).
std::string countText(double value) {
  if (value == std::floor(value) && std::abs(value) < 1e15)
    return std::to_string(static_cast<long long>(value));
  return numberText(value);
}

}  // namespace

SettingCheck checkSize(double value, const SizeRule& rule, bool allow_large,
                       std::string_view cost) {
  const std::string found = countText(value);
  if (!std::isfinite(value) || value != std::floor(value))
    return SettingProblem{"expected a whole number, found " + found};
  if (value < static_cast<double>(rule.minimum))
    return SettingProblem{"must be at least " + std::to_string(rule.minimum) + ", found " + found};
  const std::string costs = cost.empty() ? "" : " (" + std::string(cost) + ")";
  if (value > rule.hard_limit)
    return SettingProblem{found + " " + std::string(rule.unit) + costs + " is more than privmap " +
                          "can hold (at most " + countText(rule.hard_limit) + ")"};
  if (value > rule.limit && !allow_large)
    return SettingProblem{found + " " + std::string(rule.unit) + costs +
                              " is more than the default limit of " + countText(rule.limit),
                          true};
  return std::nullopt;
}

void require(const SettingCheck& check, std::string_view field, std::string_view lift_hint) {
  if (!check) return;
  std::string message = std::string(field) + ": " + check->message;
  if (check->liftable && !lift_hint.empty()) message += "; " + std::string(lift_hint);
  throw InputError(message);
}

}  // namespace privmap
