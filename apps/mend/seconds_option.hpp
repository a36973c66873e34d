#pragma once
// Numeric options checked before the command runs, each a usage error naming the option and the valid range.
// Options given in seconds (--at, --time-limit): a finite number within the range of times the model accepts
// (model/number.hpp) and within [least, most]. Other real-valued options (--review-sigma, --speed,
// --temperature): a finite number within [least, most]; CLI::Range alone lets nan through, as every
// comparison with nan is false. And the two options every planning command shares: --time-limit and --seed.
#include <mend/model/number.hpp>

#include <CLI/CLI.hpp>

#include <charconv>
#include <cstdint>
#include <cmath>
#include <optional>
#include <string>

namespace mend::cli {
namespace option_text {

inline std::string shown(const std::string& text) { return text.size() > 40 ? text.substr(0, 40) + "..." : text; }

// All of the text as a number ("nan" and "inf" included), else nothing; a number too large for a double is
// infinite.
inline std::optional<double> number(const std::string& text) {
  double value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (end != text.data() + text.size() || text.empty()) return std::nullopt;
  if (ec == std::errc::result_out_of_range) return text.starts_with('-') ? -HUGE_VAL : HUGE_VAL;
  if (ec != std::errc()) return std::nullopt;
  return value;
}

inline std::string range(double least, double most) {
  return model::format_number(least) + ".." + model::format_number(most);
}

}  // namespace option_text

inline CLI::Validator seconds_option(double least, double most = model::max_time_s) {
  return CLI::Validator(
      [least, most](std::string& text) -> std::string {
        const std::string shown = option_text::shown(text);
        const auto value = option_text::number(text);
        if (!value) return "'" + shown + "' is not a number of seconds";
        if (auto problem = model::time_range_problem(*value)) return shown + " s is " + *problem;
        if (*value < least || *value > most) return shown + " s is outside " + option_text::range(least, most) + " s";
        return {};
      },
      "SECONDS in [" + model::format_number(least) + " - " + model::format_number(most) + "]");
}

inline CLI::Validator number_option(double least, double most) {
  return CLI::Validator(
      [least, most](std::string& text) -> std::string {
        const std::string shown = option_text::shown(text);
        const auto value = option_text::number(text);
        if (!value) return "'" + shown + "' is not a number: give one in " + option_text::range(least, most);
        if (!std::isfinite(*value) || *value < least || *value > most)
          return shown + " is not a finite number in " + option_text::range(least, most);
        return {};
      },
      "NUMBER in [" + model::format_number(least) + " - " + model::format_number(most) + "]");
}

// --time-limit SECONDS, the planner's limit (0..1e6 s).
inline void add_time_limit_option(CLI::App& app, double& seconds, const std::string& what) {
  app.add_option("--time-limit", seconds, what)->check(seconds_option(0, 1e6))->capture_default_str();
}

// What --seed means on every command (docs/cli.md): the seed of every random draw the command makes, so that
// the same seed and the same input give the same result. The LLM's sampling seed is --llm-seed.
inline const char* const seed_meaning =
    "Seed of the command's random draws (the planner's search; in a run also the sampled durations and review "
    "delays): the same seed and input give the same result";

inline void add_seed_option(CLI::App& app, std::uint64_t& seed) {
  app.add_option("--seed", seed, seed_meaning)->capture_default_str();
}

}  // namespace mend::cli
