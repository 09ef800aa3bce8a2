#include "privmap/labels/privacy_cost.hpp"

#include <cassert>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <system_error>

#include "privmap/foundation/input_error.hpp"
#include "privmap/foundation/number_list.hpp"

namespace privmap::batch {

namespace {

constexpr std::string_view kRule = "(w > 1 protects privacy, w < -1 seeks it, |w| = 1 ignores it)";

std::string shortest(double w) {
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, w);
  return ec == std::errc() ? std::string(buffer, end) : std::string("?");
}

[[noreturn]] void rejectWeight(const std::string& field, double w, std::string_view text) {
  const char* why = !std::isfinite(w)   ? "it must be finite, with |w| at least 1 "
                    : std::abs(w) < 1.0 ? "|w| must be at least 1 "
                                        : "|w| must be at most 1e6, beyond which no path ranks "
                                          "differently (docs/limits.md) ";
  throw InputError(field + ": privacy weight " + std::string(text) + " is not allowed: " + why +
                   std::string(kRule));
}

std::string listHint() {
  return "expected a comma-separated list of weights such as " +
         formatPrivacyWeights(paperWeights());
}

}  // namespace

std::string formatPrivacyWeights(std::span<const double> weights) {
  std::string out;
  for (const double w : weights) {
    if (!out.empty()) out += ',';
    out += shortest(w);
  }
  return out;
}

void requireValidPrivacyWeight(double w, const std::string& field) {
  if (!isValidPrivacyWeight(w)) rejectWeight(field, w, shortest(w));
}

void privacyCosts(double w, std::span<const double> lengths, std::span<const double> violations,
                  std::span<double> out) noexcept {
  assert(isValidPrivacyWeight(w));
  assert(lengths.size() == violations.size() && out.size() == lengths.size());
  const std::size_t n = out.size();
  const double* l = lengths.data();
  const double* v = violations.data();
  double* c = out.data();
  if (w > 1.0) {
    for (std::size_t i = 0; i < n; ++i) c[i] = detail::preservingCost(w, l[i], v[i]);
  } else if (w < -1.0) {
    const double magnitude = -w;
    for (std::size_t i = 0; i < n; ++i) c[i] = detail::violatingCost(magnitude, l[i], v[i]);
  } else {
    for (std::size_t i = 0; i < n; ++i) c[i] = l[i];
  }
}

void targetedCosts(double w, double others_weight, std::span<const double> lengths,
                   std::span<const double> targets, std::span<const double> others,
                   std::span<double> out) noexcept {
  if (std::abs(others_weight) == 1.0) return privacyCosts(w, lengths, targets, out);
  assert(others.size() == lengths.size());
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = targetedCost(w, others_weight, lengths[i], targets[i], others[i]);
}

std::vector<double> parsePrivacyWeights(std::string_view list, const std::string& field) {
  NumberListRules rules{"weight", "weights", listHint(), {}};
  rules.check = [&](double w, const std::string& quoted) {
    if (!isValidPrivacyWeight(w)) rejectWeight(field, w, quoted);
  };
  return parseNumberList(list, field, rules);
}

}  // namespace privmap::batch
