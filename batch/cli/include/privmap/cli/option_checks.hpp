#pragma once
// Option checks every subcommand shares, so that no option silently wraps, truncates or
// accepts what its command cannot use.

#include <cstddef>
#include <string>

#include "privmap/kernels/visibility.hpp"

namespace CLI {
class App;
class Option;
class Validator;
}  // namespace CLI

namespace privmap::batch {

/// For options read into std::size_t or std::uint64_t: refuses a negative number (which would
/// wrap to 18446744073709551611), a fraction or anything that is not a whole number.
const CLI::Validator& wholeNumber();

/// --threads: 0 (every core) to 1024.
CLI::Option* addThreadsOption(CLI::App& cmd, std::size_t& threads);

/// --allow-large: run work sizes over privmap's default limits (docs/limits.md).
CLI::Option* addAllowLargeFlag(CLI::App& cmd, bool& allow_large);

/// The camera model options of a command that labels: --model, --occlusion, --rays and
/// --resolution (given: `resolution_given` is set after parsing by cmd.count).
struct VisibilityOptions {
  std::string model = "rays", occlusion = "on";
  double rays = kernels::kDefaultRayCount;  ///< checked as a number by visibilitySettings
  double resolution = 0.0;
};
void addVisibilityOptions(CLI::App& cmd, VisibilityOptions& options,
                          const std::string& resolution_help);

}  // namespace privmap::batch
