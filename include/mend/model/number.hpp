#pragma once
// Numbers as mend handles them: the range of times and durations every input is held to, and the two
// ways numbers are written (for people, and for files that are read again).
#include <optional>
#include <string>

namespace mend::model {

// The largest time or duration mend accepts, in seconds (about 31.7 years), and its negative the smallest.
// The planner counts on an integer clock of down to 1 ms, so one value is at most 1e12 ticks and a sum
// over millions of tasks stays far below the 64-bit limit (9.2e18); a value outside the range, NaN or
// infinity is refused where it enters (files, procedures, command-line options).
inline constexpr double max_time_s = 1e9;

// Why `seconds` cannot be a time or duration (it is NaN, infinite, or beyond ±max_time_s), as a phrase
// that follows the value in a message ("... is 1e+29 s: <phrase>"); nullopt when it can.
[[nodiscard]] std::optional<std::string> time_range_problem(double seconds);
// What to tell the user who wrote such a value.
[[nodiscard]] std::string time_range_hint();

// A number for people (messages, summaries, charts, exported-model comments): at most 15 significant
// digits, so the binary fraction's tail (0.30000000000000004) is not shown; no trailing zeros, no "-0";
// 870 -> "870", 2.5 -> "2.5", 1e29 -> "1e+29".
[[nodiscard]] std::string format_number(double value);
// The same, rounded to at most `decimals` digits after the point first (percentages, run times).
[[nodiscard]] std::string format_number(double value, int decimals);

// The shortest text that reads back as exactly `value`, for what mend or a solver reads again (schedule,
// state and cell files, exported models).
[[nodiscard]] std::string exact_number(double value);

}  // namespace mend::model
