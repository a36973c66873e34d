#include <mend/usecase/cell_input.hpp>

namespace mend::usecase {
namespace {

model::Error usage(std::string message) { return {std::move(message), {}, model::ErrorKind::unreadable}; }

}  // namespace

const std::vector<std::pair<std::string, io::Compat>>& compat_names() {
  static const std::vector<std::pair<std::string, io::Compat>> names{{"strict", io::Compat::strict},
                                                                     {"authors", io::Compat::authors}};
  return names;
}

std::string_view compat_name(io::Compat compat) {
  for (const auto& [name, value] : compat_names())
    if (value == compat) return name;
  return "strict";
}

procedure::ValidateOptions validate_options(io::Compat compat) {
  procedure::ValidateOptions options;
  options.allow_missing_durations = compat == io::Compat::authors;
  return options;
}

std::expected<std::vector<CellFiles>, model::Error> cells(const CellInput& input, CellCount count) {
  if (input.three_files()) {
    if (input.htn.empty() || input.task_model.empty() || input.problem.empty())
      return std::unexpected(usage("the authors' files need all three: the HTN, the task model and the problem "
                                   "description (--htn, --task-model, --problem)"));
    if (!input.paths.empty())
      return std::unexpected(usage("give either a cell file or the authors' three files, not both"));
    return std::vector<CellFiles>{{{}, input.htn, input.task_model, input.problem}};
  }
  if (input.paths.empty())
    return std::unexpected(usage("no cell given: name a cell file, or the authors' three files (--htn, --task-model, "
                                 "--problem)"));
  if (count == CellCount::one && input.paths.size() > 1)
    return std::unexpected(usage("one cell is read here; got " + std::to_string(input.paths.size())));
  std::vector<CellFiles> out;
  for (const auto& path : input.paths) out.push_back({path, {}, {}, {}});
  return out;
}

std::expected<io::LoadedCell, model::Error> load(const CellFiles& cell, io::Compat compat, io::InputFormat format) {
  const io::LoadOptions options{.compat = compat, .format = format};
  if (cell.path.empty()) return io::load_authors_cell(cell.htn, cell.task_model, cell.problem, options);
  return io::load_cell(cell.path, options);
}

std::expected<io::LoadedCell, model::Error> check(const CellFiles& cell, io::Compat compat) {
  if (cell.path.empty()) return load(cell, compat);
  return io::check_cell(cell.path, {.compat = compat});
}

}  // namespace mend::usecase
