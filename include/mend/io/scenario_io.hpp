#pragma once
// The scenario file (docs/run.md): a name, an optional seed, and events in time order, each a contingency
// (or several detected together) with an optional expert instruction, or an agent coming back.
#include <mend/io/document.hpp>
#include <mend/model/cell.hpp>
#include <mend/model/scenario.hpp>

#include <expected>
#include <filesystem>

namespace mend::io {

// Reads and checks the file against the cell: times are finite, not negative and in order; every node, agent
// and part named exists. Each problem at file:line:column with the fix; syntax problems are `unreadable`,
// content problems `invalid`.
[[nodiscard]] std::expected<model::Scenario, model::Error> read_scenario(const std::filesystem::path& path,
                                                                         const model::Cell& cell);
// The same for the file's text already read.
[[nodiscard]] std::expected<model::Scenario, model::Error> scenario_from_text(std::string_view text,
                                                                             const std::filesystem::path& path,
                                                                             const model::Cell& cell);
// Events as JSON lines (a file, or "-" for standard input, read to its end): one event object per line, in
// the scenario's event form; blank lines are skipped. Errors name path:line.
[[nodiscard]] std::expected<model::Scenario, model::Error> read_event_lines(const std::string& path,
                                                                            const model::Cell& cell);
// The same for text already read (`path` names it in errors).
[[nodiscard]] std::expected<model::Scenario, model::Error> event_lines_from_text(std::string_view text,
                                                                                const std::string& path,
                                                                                const model::Cell& cell);
// The same for a parsed document; `file` names it in the error (a scenario without a name keeps it empty).
[[nodiscard]] std::expected<model::Scenario, model::Error> scenario_from_document(const Value& document,
                                                                                  const model::Cell& cell,
                                                                                  const std::string& file);

}  // namespace mend::io
