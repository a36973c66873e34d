#include "output.hpp"

#include <iostream>

namespace mend::cli {

void add_json_flag(CLI::App& app, bool& json, const std::string& shape) {
  app.add_flag("--json", json,
               "Print the result as one JSON object on stdout, with ok, diagnostics and exit_code" +
                   (shape.empty() ? std::string() : ": " + shape));
}

int exit_code(const model::Error& error) {
  return error.kind == model::ErrorKind::invalid ? problems : bad_input;
}

void print_diagnostics(std::ostream& out, const model::Diagnostics& diagnostics) { out << diagnostics.str(); }

int print_json(report::Json result, int code) {
  result["exit_code"] = code;
  std::cout << report::dump(result) << "\n";
  return code;
}

int report_error(const std::string& input, const model::Error& error, bool json) {
  const int code = exit_code(error);
  if (json) return print_json(report::failure(input, error), code);
  // The details name their places; the summary line alone only when there are none.
  const std::string prefix = input.empty() ? std::string("mend") : input;
  if (error.details.items.empty())
    std::cerr << prefix << ": " << error.message << "\n";
  else
    print_diagnostics(std::cerr, error.details);
  const char* outcome = error.kind == model::ErrorKind::unwritable ? "output not written"
                        : code == bad_input                            ? "cannot be read"
                                                                       : "has problems";
  std::cerr << prefix << ": " << outcome << " (exit " << code << ")\n";
  return code;
}

int report_usage(const std::string& command, const std::string& message, bool json) {
  if (json) return print_json(report::failure({}, model::Error{message, {}, model::ErrorKind::unreadable}), bad_input);
  std::cerr << "mend " << command << ": " << message << " (see `mend " << command << " --help`)\n";
  return bad_input;
}

std::expected<void, model::Error> write_files(const std::vector<io::OutputFile>& files) {
  return io::write_outputs(files, {});
}

}  // namespace mend::cli
