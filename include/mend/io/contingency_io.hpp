#pragma once
// The contingency file (docs/contingency.md): what went wrong, where, as detected by the cell monitor.
// One contingency as a map, or several under `contingencies:` (detected together, handled together).
#include <mend/io/document.hpp>
#include <mend/model/cell.hpp>
#include <mend/model/contingency.hpp>

#include <expected>
#include <filesystem>
#include <string>
#include <vector>

namespace mend::io {

struct ContingencyEntry {
  model::Contingency contingency;
  std::string procedure;  // the name of the procedure that handles it; empty = the one at the same position
  model::SourceMark mark;
};

// Reads and checks the file against the cell: the failed node, agent and part must exist (each problem at
// file:line:column with a fix). Syntax problems are `unreadable`, content problems `invalid`.
[[nodiscard]] std::expected<std::vector<ContingencyEntry>, model::Error> read_contingencies(
    const std::filesystem::path& path, const model::Cell& cell);
[[nodiscard]] std::expected<std::vector<ContingencyEntry>, model::Error> contingencies_from_document(
    const Value& document, const model::Cell& cell);
// One contingency map, appended to `out`; its problems go to `problems` at their marks. A scenario may leave
// `failed` out (the agent's running task), so whether it is required is the caller's.
void read_contingency_entry(const Value& value, const model::Cell& cell, bool failed_required,
                            std::vector<ContingencyEntry>& out, model::Diagnostics& problems);

}  // namespace mend::io
