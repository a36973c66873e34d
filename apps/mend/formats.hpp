#pragma once
// Output formats, chosen the same way by every command: --format NAME when given, else by the output file's
// suffix, else the command's default. Commands that write several files take each one's format from its
// suffix.
#include <mend/io/document.hpp>
#include <mend/io/schedule_io.hpp>
#include <mend/model/cell.hpp>
#include <mend/schedule/schedule.hpp>
#include <mend/viz/gantt.hpp>

#include <CLI/CLI.hpp>

#include <expected>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace mend::cli {

template <class Format>
struct FormatTable {
  std::vector<std::pair<std::string, Format>> names;     // what --format accepts
  std::vector<std::pair<std::string, Format>> suffixes;  // ".json" -> its format
};

// Adds --format NAME (one of the table's names) to a command; `flags` may add an older name ("--format,--to").
template <class Format>
CLI::Option* add_format_option(CLI::App& app, std::string& named, const FormatTable<Format>& table,
                               const std::string& help, const std::string& flags = "--format") {
  std::vector<std::string> names;
  for (const auto& [name, format] : table.names) names.push_back(name);
  return app.add_option(flags, named, help)->check(CLI::IsMember(names));
}

// The name --format gives a format.
template <class Format>
std::string format_name(const FormatTable<Format>& table, Format format) {
  for (const auto& [name, f] : table.names)
    if (f == format) return name;
  return {};
}

// The format named, else the one the path's suffix says, else the fallback; without one, a usage message
// that asks for --format.
template <class Format>
std::expected<Format, std::string> choose_format(const std::string& named, const std::string& path,
                                                 const FormatTable<Format>& table,
                                                 std::type_identity_t<std::optional<Format>> fallback = std::nullopt) {
  for (const auto& [name, format] : table.names)
    if (name == named) return format;
  for (const auto& [suffix, format] : table.suffixes)
    if (path.ends_with(suffix)) return format;
  if (fallback) return *fallback;
  std::string names;
  for (const auto& [name, format] : table.names) names += (names.empty() ? "" : ", ") + name;
  return std::unexpected("name the output format with --format (" + names + "): the name '" + path +
                         "' does not say it");
}

enum class CellFormat { native_yaml, native_json, authors };
[[nodiscard]] const FormatTable<CellFormat>& cell_formats();

// States: YAML or JSON.
[[nodiscard]] const FormatTable<io::Syntax>& state_formats();

enum class ScheduleFormat { json, csv, allocation, gantt };
[[nodiscard]] const FormatTable<ScheduleFormat>& schedule_formats();

// A schedule in the given format (the facts go into mend's JSON, the Gantt options into the chart).
[[nodiscard]] std::string schedule_text(ScheduleFormat format, const model::Cell& cell,
                                        const schedule::Schedule& schedule, const io::ScheduleFacts& facts,
                                        const viz::GanttOptions& gantt);

}  // namespace mend::cli
