#pragma once
// The execution-state file (docs/state-format.md): the time `now`, the progress of tasks
// (done / running / failed; unlisted tasks are pending) and the windows when agents are away.
// YAML or JSON with the same keys; names are the cell's task and agent ids.
#include <mend/io/document.hpp>
#include <mend/model/cell.hpp>
#include <mend/model/state.hpp>

#include <expected>
#include <filesystem>
#include <string>

namespace mend::io {

// Reads and validates a state against its cell. The error lists every problem, each at file:line:column
// with a fix (unknown task or agent, an agent that cannot do the task, a running task without a start, a
// done task that ends after now, ...): kind `unreadable` for syntax, `invalid` for content.
[[nodiscard]] std::expected<model::ExecutionState, model::Error> read_state(const std::filesystem::path& path,
                                                                            const model::Cell& cell);
[[nodiscard]] std::expected<model::ExecutionState, model::Error> parse_state(std::string_view text, Syntax syntax,
                                                                             const model::Cell& cell,
                                                                             const std::string& file = "<state>");
// The same state read from an already parsed document.
[[nodiscard]] std::expected<model::ExecutionState, model::Error> state_from_document(const Value& document,
                                                                                     const model::Cell& cell);

// Writes a state that read_state reads back unchanged.
[[nodiscard]] std::string write_state(const model::Cell& cell, const model::ExecutionState& state, Syntax syntax);

}  // namespace mend::io
