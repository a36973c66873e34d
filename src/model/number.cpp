#include <mend/model/number.hpp>

#include <charconv>
#include <cmath>

namespace mend::model {
namespace {

// The shortest round-trip text when precision is empty.
std::string chars(double value, std::chars_format format, std::optional<int> precision) {
  if (value == 0) return "0";  // also folds -0
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[400];  // fixed notation of the largest double has 309 digits
  const auto [end, ec] = precision ? std::to_chars(buffer, buffer + sizeof buffer, value, format, *precision)
                                   : std::to_chars(buffer, buffer + sizeof buffer, value, format);
  return ec == std::errc() ? std::string(buffer, end) : std::string("?");
}

}  // namespace

std::optional<std::string> time_range_problem(double seconds) {
  if (std::isnan(seconds)) return "not a number";
  if (std::isinf(seconds)) return "not a finite number of seconds";
  if (std::abs(seconds) > max_time_s)
    return "beyond the largest time mend handles, " + format_number(max_time_s) + " s (about 31 years)";
  return std::nullopt;
}

std::string time_range_hint() {
  return "give a finite number of seconds between -" + format_number(max_time_s) + " and " +
         format_number(max_time_s);
}

std::string format_number(double value) { return chars(value, std::chars_format::general, 15); }

std::string format_number(double value, int decimals) {
  const double scale = std::pow(10.0, decimals);
  const double rounded = std::round(value * scale) / scale;
  return format_number(std::isfinite(rounded) ? rounded : value);
}

std::string exact_number(double value) {
  // Plain digits read best ("1000000", not "1e+06"); the exponent form only where they would run long.
  std::string fixed = chars(value, std::chars_format::fixed, std::nullopt);
  return fixed.size() <= 24 ? fixed : chars(value, std::chars_format::general, std::nullopt);
}

}  // namespace mend::model
