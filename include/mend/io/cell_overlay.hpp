#pragma once
// A rules file adds to a loaded cell what its format could not say: parts, which tasks install which
// part, stations (one the contingency cell) and the disassembly rules. It is how cells in the authors'
// format get what the contingency manager needs (docs/contingency.md). The sections are the native
// format's, plus `task_parts: {task id: [part ids]}`.
#include <mend/model/cell.hpp>
#include <mend/model/diagnostic.hpp>

#include <expected>
#include <filesystem>

namespace mend::io {

// All or nothing: on any problem the cell is left unchanged and every problem is listed.
[[nodiscard]] std::expected<void, model::Error> apply_rules(model::Cell& cell, const std::filesystem::path& path);

}  // namespace mend::io
