#include "output.hpp"

#include "interrupt.hpp"

#include <fstream>
#include <iostream>

namespace mend::cli {

int exit_code(const model::Error& error) {
  return error.kind == model::ErrorKind::unreadable ? bad_input : problems;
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
  std::cerr << prefix << ": " << (code == bad_input ? "cannot be read" : "has problems") << " (exit " << code << ")\n";
  return code;
}

int report_usage(const std::string& command, const std::string& message, bool json) {
  if (json) return print_json(report::failure({}, model::Error{message, {}, model::ErrorKind::unreadable}), bad_input);
  std::cerr << "mend " << command << ": " << message << " (see `mend " << command << " --help`)\n";
  return bad_input;
}

std::expected<void, model::Error> write_file(const std::string& path, const std::string& text) {
  const HoldInterrupt hold;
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
