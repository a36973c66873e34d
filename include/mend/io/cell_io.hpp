#pragma once
// Reading and writing cells: the native single-file format (YAML or JSON, docs/cell-format.md)
// and the paper authors' three-file format (HTN, task model, problem description).
#include <mend/io/document.hpp>
#include <mend/model/cell.hpp>
#include <mend/model/diagnostic.hpp>

#include <expected>
#include <filesystem>
#include <string>
#include <vector>

namespace mend::io {

// strict refuses the authors' data defects; authors reads them the way the authors' solver did
// (each deviation reported as a warning).
enum class Compat { strict, authors };

// What a cell file is: told by its content (detect), or a flexible job-shop text file whatever it starts with.
enum class InputFormat { detect, fjsp };

struct LoadOptions {
  Compat compat = Compat::strict;
  InputFormat format = InputFormat::detect;
};

struct LoadedCell {
  model::Cell cell;
  model::Diagnostics diagnostics;  // warnings (and in compat mode: each deviation)
  std::vector<std::filesystem::path> files;  // every file read for it (what an output must not replace)
};

// Loads a cell from: a native file (.yaml/.yml/.json whose top level has the key `mend`), an authors'
// problem description (top level has `htn_model_id`/`task_model_id`; the HTN and task model are found
// beside it), a flexible job-shop (FJSP) text file (its first non-blank character is a digit, or
// InputFormat::fjsp), or an authors' HTN file given alone (then a task model must be passed via load_authors_cell).
// On success the cell is valid (model::validate passes, with zero durations allowed in compat mode) and
// diagnostics holds only warnings. On failure, Error.details lists EVERY problem found (not just the first).
std::expected<LoadedCell, model::Error> load_cell(const std::filesystem::path& path, const LoadOptions& = {});
std::expected<LoadedCell, model::Error> load_authors_cell(const std::filesystem::path& htn,
                                                          const std::filesystem::path& task_model,
                                                          const std::filesystem::path& problem_description,
                                                          const LoadOptions& = {});

// Loads and lists every problem (errors and warnings) without failing on content problems: what
// `mend validate` prints. Returns an Error only when the input cannot be read at all (missing file,
// directory, not YAML/JSON...).
std::expected<LoadedCell, model::Error> check_cell(const std::filesystem::path& path, const LoadOptions& = {});

// The cell as native YAML or JSON; refused (an `unwritable` error naming the deepest node) when its HTN is
// nested deeper than mend's readers take back (about 239 levels, docs/robustness.md).
std::expected<std::string, model::Error> write_native(const model::Cell&, Syntax);

// Writes <dir>/<stem>_htn.yaml, <stem>_task_model.yaml, <stem>_problem_description.yaml through
// write_outputs (none of them may replace one of `inputs`); error if the cell holds content the authors'
// format cannot express, if the stem is not a plain file name (io::unsafe_stem), or if the HTN is nested deeper
// than the readers take back; what is lost
// (non-deterministic durations, parts, stations, agent kinds) is listed as warnings in the returned Diagnostics.
std::expected<model::Diagnostics, model::Error> write_authors(const model::Cell&, const std::filesystem::path& dir,
                                                              const std::string& stem,
                                                              const std::vector<std::filesystem::path>& inputs = {});

}  // namespace mend::io
