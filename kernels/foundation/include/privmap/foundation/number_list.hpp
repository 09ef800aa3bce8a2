#pragma once
// Comma-separated lists of numbers as options take them ("1,2,5,10,-2,-5,-10",
// "1.05,1.1,1.2,1.4"): every item a number, none repeated, each allowed by the caller's rule;
// anything else is one InputError line naming the option and the item.

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace privmap {

/// What a list holds, for its messages, and which values it allows.
struct NumberListRules {
  std::string noun = "value";     ///< one item: "weight"
  std::string plural = "values";  ///< "weights"
  std::string hint;               ///< "expected a comma-separated list of weights such as …"
  /// Throws InputError for a value the list does not allow; `quoted` is the item as written,
  /// in quotes ("'0.5'").
  std::function<void(double value, const std::string& quoted)> check;
};

/// Parses a list such as "1, 2,+5" (spaces around items and a leading '+' allowed, order kept).
/// Throws InputError "<field>: …" for an empty list, an empty item, something that is not a
/// number, a number out of range, a repeated value, or one `rules.check` refuses.
std::vector<double> parseNumberList(std::string_view list, const std::string& field,
                                    const NumberListRules& rules);

}  // namespace privmap
