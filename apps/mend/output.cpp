#include "cell_options.hpp"

#include <fstream>
#include <iostream>

namespace mend::cli {

void add_cell_options(CLI::App& app, CellSource& source, CellArity arity) {
  const char* help = arity == CellArity::many
                         ? "Cell files: native (.yaml/.yml/.json) or the authors' problem description (its HTN and "
                           "task model are read from beside it)"
                         : "Cell file: native (.yaml/.yml/.json) or the authors' problem description (its HTN and "
                           "task model are read from beside it)";
  auto* positional = app.add_option("CELL", source.paths, help);
  if (arity == CellArity::one) positional->expected(0, 1);
  app.add_option("--htn", source.htn, "The authors' HTN file (with --task-model and --problem, instead of CELL)");
  app.add_option("--task-model", source.task_model, "The authors' task model file");
  app.add_option("--problem", source.problem, "The authors' problem description file");
}

std::expected<std::vector<CellRef>, std::string> cells(const CellSource& source, CellArity arity) {
  if (source.three_files()) {
    if (source.htn.empty() || source.task_model.empty() || source.problem.empty())
      return std::unexpected(std::string("the authors' files need all three of --htn, --task-model and --problem"));
    if (!source.paths.empty())
      return std::unexpected(std::string("give either CELL or --htn/--task-model/--problem, not both"));
    return std::vector<CellRef>{{source.htn, {}}};
  }
  if (source.paths.empty())
    return std::unexpected(std::string("no cell given: name a CELL file, or --htn, --task-model and --problem"));
  if (arity == CellArity::one && source.paths.size() > 1)
    return std::unexpected(std::string("this command reads one cell; got ") + std::to_string(source.paths.size()));
  std::vector<CellRef> out;
  for (const auto& p : source.paths) out.push_back({p, p});
  return out;
}

io::LoadOptions load_options(const GlobalOptions& global) {
  io::LoadOptions options;
  options.compat = global.compat == "authors" ? io::Compat::authors : io::Compat::strict;
  return options;
}

std::expected<io::LoadedCell, model::Error> load(const CellRef& ref, const CellSource& source,
                                                 const GlobalOptions& global) {
  if (ref.path.empty()) return io::load_authors_cell(source.htn, source.task_model, source.problem, load_options(global));
  return io::load_cell(ref.path, load_options(global));
}

std::expected<io::LoadedCell, model::Error> check(const CellRef& ref, const CellSource& source,
                                                  const GlobalOptions& global) {
  if (ref.path.empty()) return load(ref, source, global);
  return io::check_cell(ref.path, load_options(global));
}

int exit_code(const model::Error& error) {
  return error.kind == model::ErrorKind::unreadable ? bad_input : problems;
}

void print_diagnostics(std::ostream& out, const model::Diagnostics& diagnostics) { out << diagnostics.str(); }

nlohmann::json to_json(const model::Diagnostic& d) {
  nlohmann::json j{{"severity", d.severity == model::Severity::error ? "error" : "warning"},
                   {"code", d.code},
                   {"message", d.message}};
  if (!d.mark.file.empty()) j["file"] = d.mark.file;
  if (d.mark.line > 0) j["line"] = d.mark.line;
  if (d.mark.column > 0) j["column"] = d.mark.column;
  if (!d.node_path.empty()) j["node_path"] = d.node_path;
  if (!d.hint.empty()) j["hint"] = d.hint;
  return j;
}

nlohmann::json to_json(const model::Diagnostics& diagnostics) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& d : diagnostics.items) list.push_back(to_json(d));
  return list;
}

int report_error(const std::string& label, const model::Error& error, bool json) {
  const int code = exit_code(error);
  if (json) {
    std::cout << dump({{"cell", label},
                       {"ok", false},
                       {"exit_code", code},
                       {"error", error.message},
                       {"diagnostics", to_json(error.details)}})
              << "\n";
  } else {
    // The details name their places; the summary line alone only when there are none.
    if (error.details.items.empty())
      std::cerr << label << ": " << error.message << "\n";
    else
      print_diagnostics(std::cerr, error.details);
    std::cerr << label << ": " << (code == bad_input ? "cannot be read" : "has problems") << " (exit " << code
              << ")\n";
  }
  return code;
}

int report_usage(const std::string& command, const std::string& message, bool json) {
  if (json)
    std::cout << dump({{"ok", false}, {"exit_code", static_cast<int>(bad_input)}, {"error", message}}) << "\n";
  else
    std::cerr << "mend " << command << ": " << message << " (see `mend " << command << " --help`)\n";
  return bad_input;
}

std::expected<void, model::Error> write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (out) out << text;
  if (out) out.flush();
  if (!out)
    return std::unexpected(model::Error{"cannot write '" + path +
                                            "' (check that its directory exists and is writable, and that it is "
                                            "not a directory)",
                                        {},
                                        model::ErrorKind::unreadable});
  return {};
}

}  // namespace mend::cli
