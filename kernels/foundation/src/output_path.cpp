#include "privmap/foundation/output_path.hpp"

#include <algorithm>
#include <string>

#include "privmap/foundation/input_error.hpp"

namespace privmap {

namespace fs = std::filesystem;

namespace {

/// True when `inner` lies inside the existing folder `folder` (both resolved).
bool isInside(const fs::path& inner, const fs::path& folder) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return false;
  const fs::path base = fs::weakly_canonical(folder, ec);
  if (ec) return false;
  const fs::path file = fs::weakly_canonical(inner, ec);
  if (ec) return false;
  const auto [end, _] = std::mismatch(base.begin(), base.end(), file.begin(), file.end());
  return end == base.end();
}

}  // namespace

void requireSafeOutput(std::string_view option, const fs::path& output,
                       std::initializer_list<NamedInput> inputs) {
  const std::string field(option);
  if (output.empty()) throw InputError(field + ": the output path is empty");
  for (const NamedInput& input : inputs) {
    std::error_code ec;
    const bool same = fs::exists(output, ec) && fs::exists(input.path, ec) &&
                      fs::equivalent(output, input.path, ec);
    if (same)
      throw InputError(field + ": " + output.string() + " is the " + std::string(input.option) +
                       " input of this command; writing it would destroy the input, so choose "
                       "another output");
    if (isInside(input.path, output))
      throw InputError(field + ": the output folder " + output.string() + " holds the " +
                       std::string(input.option) + " input " + input.path.string() +
                       "; choose another output folder");
  }
}

}  // namespace privmap
