#pragma once
// Options given in seconds (--at, --time-limit): a finite number within the range of times the model
// accepts (model/number.hpp) and within [least, most]; anything else is a usage error naming the option.
#include <mend/model/number.hpp>

#include <CLI/CLI.hpp>

#include <charconv>
#include <string>

namespace mend::cli {

inline CLI::Validator seconds_option(double least, double most = model::max_time_s) {
  return CLI::Validator(
      [least, most](std::string& text) -> std::string {
        const std::string shown = text.size() > 40 ? text.substr(0, 40) + "..." : text;
        double value = 0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (ec != std::errc() || end != text.data() + text.size()) return "'" + shown + "' is not a number of seconds";
        if (auto problem = model::time_range_problem(value)) return shown + " s is " + *problem;
        if (value < least || value > most)
          return shown + " s is outside " + model::format_number(least) + ".." + model::format_number(most) + " s";
        return {};
      },
      "SECONDS in [" + model::format_number(least) + " - " + model::format_number(most) + "]");
}

}  // namespace mend::cli
