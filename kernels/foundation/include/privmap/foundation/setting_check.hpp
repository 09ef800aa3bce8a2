#pragma once
// Checks of numeric settings that say what is wrong without naming the setting, so that each
// caller names it its own way: the command line as "--queries", an experiment file as
// "paper.yaml:5: defaults.queries", a library caller as "queries".
//
// Work-size settings (vertices, queries, rays, segments) also have a default limit, well above
// what the studies here use and below what would run for hours or out of memory. A value over
// it is refused before any work starts, unless the caller says it means it (`allow_large`: the
// command line's --allow-large, an experiment's `allow_large: true`). A hard limit (what the
// file formats or memory can hold at all) is never lifted.

#include <optional>
#include <string>
#include <string_view>

namespace privmap {

/// What is wrong with one setting's value.
struct SettingProblem {
  std::string message;    ///< e.g. "must be at least 2, found -5"
  bool liftable = false;  ///< allow_large would accept the value
};
using SettingCheck = std::optional<SettingProblem>;

/// A work size: whole, at least `minimum`, at most `limit` (or `hard_limit` with allow_large).
/// `unit` names what is counted ("queries"); `cost` (optional) says what the value would cost,
/// e.g. "about 7e+08 searches".
struct SizeRule {
  long long minimum = 1;
  double limit = 0.0;
  double hard_limit = 0.0;
  std::string_view unit;
};
SettingCheck checkSize(double value, const SizeRule& rule, bool allow_large,
                       std::string_view cost = {});

/// Throws InputError "<field>: <message>" (plus "; <lift_hint>" when allow_large would accept
/// the value) when `check` holds a problem.
void require(const SettingCheck& check, std::string_view field, std::string_view lift_hint);

/// How the command line lifts a size limit, for require().
inline constexpr std::string_view kCommandLineLiftHint = "pass --allow-large to run it anyway";

}  // namespace privmap
