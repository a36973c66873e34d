#pragma once
// How a user names a cell, the same in every front end (the command line, the executor, the server): a
// native cell file, an authors' problem description (its HTN and task model are read from beside it), or
// the authors' three files named one by one; and the one compatibility switch that chooses how the
// authors' known defects are read.
#include <mend/io/cell_io.hpp>
#include <mend/model/diagnostic.hpp>
#include <mend/procedure/validate.hpp>

#include <expected>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace mend::usecase {

// The names of the readings, for options and messages: "strict" and "authors".
[[nodiscard]] const std::vector<std::pair<std::string, io::Compat>>& compat_names();
[[nodiscard]] std::string_view compat_name(io::Compat compat);
// What a reading implies for procedure validation: the authors' reading gives tasks without a duration 0 s.
[[nodiscard]] procedure::ValidateOptions validate_options(io::Compat compat);

// One cell: a file (native, or an authors' problem description), or the authors' three files.
struct CellFiles {
  std::string path;  // empty for the three files
  std::string htn;
  std::string task_model;
  std::string problem;
  // For messages and reports: the path, or the HTN file of the three.
  [[nodiscard]] const std::string& label() const { return path.empty() ? htn : path; }
};

// The cells a request names: paths, or the three files (not both).
struct CellInput {
  std::vector<std::string> paths;
  std::string htn;
  std::string task_model;
  std::string problem;
  [[nodiscard]] bool three_files() const { return !htn.empty() || !task_model.empty() || !problem.empty(); }
};

enum class CellCount { one, many };

// The cells named, one entry per path or one for the three files. A usage error (kind `unreadable`) says
// what to change: neither or both forms given, an incomplete set of three, several cells where one is read.
[[nodiscard]] std::expected<std::vector<CellFiles>, model::Error> cells(const CellInput& input, CellCount count);

// Strict load: fails when the content is invalid (what showing, converting and planning need). A file's
// format is told by its content unless `format` names it.
[[nodiscard]] std::expected<io::LoadedCell, model::Error> load(const CellFiles& cell, io::Compat compat,
                                                               io::InputFormat format = io::InputFormat::detect);
// Lists every problem; fails only when the input cannot be read. The three files are read with the strict
// loader, whose error then carries every content problem (kind invalid).
[[nodiscard]] std::expected<io::LoadedCell, model::Error> check(const CellFiles& cell, io::Compat compat);

}  // namespace mend::usecase
