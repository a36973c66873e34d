#pragma once
// The evaluation suite file (docs/eval.md): a name, the cell, the case study with the published figures it is
// compared with, and the scenarios, each a contingency with its time, instruction, seed procedure and expected
// properties.
#include <mend/io/document.hpp>
#include <mend/model/cell.hpp>
#include <mend/model/suite.hpp>

#include <expected>
#include <filesystem>
#include <functional>

namespace mend::io {

// Gives the cell a suite names (its path resolved against the suite's folder), or why it cannot be read.
using SuiteCellLoader = std::function<std::expected<const model::Cell*, model::Error>(const std::filesystem::path&)>;

// Reads and checks the file: known keys, a category per scenario, times finite and not negative, names unique,
// step kinds known, every node, agent and part named in the cell, seed files present, the case study one of
// the scenarios. Each problem at file:line:column with the fix; syntax problems are `unreadable`, content
// problems `invalid`. Relative paths in the result are resolved.
[[nodiscard]] std::expected<model::Suite, model::Error> read_suite(const std::filesystem::path& path,
                                                                   const SuiteCellLoader& load_cell);

}  // namespace mend::io
