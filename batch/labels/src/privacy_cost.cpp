#include "privmap/labels/privacy_cost.hpp"

#include <cassert>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <system_error>

#include "privmap/foundation/input_error.hpp"

namespace privmap::batch {

namespace {

constexpr std::string_view kWhitespace = " \t\r\n";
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

// Appended rather than built with "'" + s: GCC 12 warns falsely (-Wrestrict) on the latter.
std::string quote(std::string_view s) {
  std::string q;
  q.reserve(s.size() + 2);
  q.push_back('\'');
  q.append(s);
  q.push_back('\'');
  return q;
}

std::string_view trim(std::string_view s) {
  const std::size_t first = s.find_first_not_of(kWhitespace);
  if (first == std::string_view::npos) return {};
  const std::size_t last = s.find_last_not_of(kWhitespace);
  return s.substr(first, last - first + 1);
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

std::vector<double> parsePrivacyWeights(std::string_view list, const std::string& field) {
  if (trim(list).empty()) throw InputError(field + ": no weights given (" + listHint() + ")");
  std::vector<double> weights;
  std::size_t item_no = 0;
  std::size_t begin = 0;
  while (true) {
    ++item_no;
    const std::size_t comma = list.find(',', begin);
    const std::size_t count = comma == std::string_view::npos ? comma : comma - begin;
    const std::string_view item = trim(list.substr(begin, count));
    if (item.empty())
      throw InputError(field + ": item " + std::to_string(item_no) + " of " + quote(list) +
                       " is empty (" + listHint() + ")");
    const std::string quoted = quote(item);
    // std::from_chars takes no leading '+', but "+2" is a fair way to write a weight.
    std::string_view digits = item;
    if (digits.size() > 1 && digits[0] == '+' && digits[1] != '-' && digits[1] != '+')
      digits.remove_prefix(1);
    double w = 0.0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), w);
    if (ec == std::errc::result_out_of_range)
      throw InputError(field + ": weight " + quoted + " is out of range");
    if (ec != std::errc() || end != digits.data() + digits.size())
      throw InputError(field + ": " + quoted + " is not a number (" + listHint() + ")");
    if (!isValidPrivacyWeight(w)) rejectWeight(field, w, quoted);
    for (std::size_t k = 0; k < weights.size(); ++k)
      if (weights[k] == w)
        throw InputError(field + ": weight " + quoted + " is repeated (item " +
                         std::to_string(k + 1) + " is the same weight)");
    weights.push_back(w);
    if (comma == std::string_view::npos) break;
    begin = comma + 1;
  }
  return weights;
}

}  // namespace privmap::batch
