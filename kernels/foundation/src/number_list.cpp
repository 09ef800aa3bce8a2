#include "privmap/foundation/number_list.hpp"

#include <charconv>
#include <cstddef>
#include <system_error>

#include "privmap/foundation/input_error.hpp"

namespace privmap {

namespace {

constexpr std::string_view kWhitespace = " \t\r\n";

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

/// One item as a number; InputError when it is not one.
double parseItem(std::string_view item, const std::string& field, const NumberListRules& rules) {
  const std::string quoted = quote(item);
  // std::from_chars takes no leading '+', but "+2" is a fair way to write a number.
  std::string_view digits = item;
  if (digits.size() > 1 && digits[0] == '+' && digits[1] != '-' && digits[1] != '+')
    digits.remove_prefix(1);
  double v = 0.0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
  if (ec == std::errc::result_out_of_range)
    throw InputError(field + ": " + rules.noun + " " + quoted + " is out of range");
  if (ec != std::errc() || end != digits.data() + digits.size())
    throw InputError(field + ": " + quoted + " is not a number (" + rules.hint + ")");
  return v;
}

}  // namespace

std::vector<double> parseNumberList(std::string_view list, const std::string& field,
                                    const NumberListRules& rules) {
  if (trim(list).empty())
    throw InputError(field + ": no " + rules.plural + " given (" + rules.hint + ")");
  std::vector<double> values;
  std::size_t item_no = 0;
  std::size_t begin = 0;
  while (true) {
    ++item_no;
    const std::size_t comma = list.find(',', begin);
    const std::size_t count = comma == std::string_view::npos ? comma : comma - begin;
    const std::string_view item = trim(list.substr(begin, count));
    if (item.empty())
      throw InputError(field + ": item " + std::to_string(item_no) + " of " + quote(list) +
                       " is empty (" + rules.hint + ")");
    const double v = parseItem(item, field, rules);
    if (rules.check) rules.check(v, quote(item));
    for (std::size_t k = 0; k < values.size(); ++k)
      if (values[k] == v)
        throw InputError(field + ": " + rules.noun + " " + quote(item) + " is repeated (item " +
                         std::to_string(k + 1) + " is the same " + rules.noun + ")");
    values.push_back(v);
    if (comma == std::string_view::npos) break;
    begin = comma + 1;
  }
  return values;
}

}  // namespace privmap
