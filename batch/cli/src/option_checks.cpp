#include "privmap/cli/option_checks.hpp"

#include <CLI/CLI.hpp>
#include <charconv>
#include <cstdint>

namespace privmap::batch {

const CLI::Validator& wholeNumber() {
  static const CLI::Validator validator(
      [](std::string& text) -> std::string {
        std::uint64_t value = 0;
        const char* end = text.data() + text.size();
        const auto [last, ec] = std::from_chars(text.data(), end, value);
        if (ec == std::errc() && last == end) return {};
        if (ec == std::errc::result_out_of_range) return "'" + text + "' is too large";
        return "expected a whole number of 0 or more, found '" + text + "'";
      },
      "WHOLE NUMBER");
  return validator;
}

CLI::Option* addThreadsOption(CLI::App& cmd, std::size_t& threads) {
  return cmd.add_option("--threads", threads, "Threads (0: all cores)")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
}

CLI::Option* addAllowLargeFlag(CLI::App& cmd, bool& allow_large) {
  return cmd.add_flag("--allow-large", allow_large,
                      "Run work sizes over the default limits (docs/limits.md)");
}

void addVisibilityOptions(CLI::App& cmd, VisibilityOptions& options,
                          const std::string& resolution_help) {
  cmd.add_option("--model", options.model, "rays (Embree bundle) or analytic (exact cone)")
      ->check(CLI::IsMember({"rays", "analytic"}))
      ->capture_default_str();
  cmd.add_option("--occlusion", options.occlusion, "Humans and obstacles hide what is behind them")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  cmd.add_option("--rays", options.rays, "Rays in the bundle")->capture_default_str();
  cmd.add_option("--resolution", options.resolution, resolution_help);
}

}  // namespace privmap::batch
