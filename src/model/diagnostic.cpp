#include <mend/model/diagnostic.hpp>

#include <algorithm>

namespace mend::model {

std::string SourceMark::str() const {
  std::string out = file;
  if (line > 0) {
    out += (out.empty() ? "line " : ":") + std::to_string(line);
    if (column > 0) out += ":" + std::to_string(column);
  }
  return out;
}

std::string Diagnostic::str() const {
  std::string out;
  if (mark.known()) out += mark.str() + ": ";
  out += severity == Severity::error ? "error: " : "warning: ";
  out += message;
  if (!node_path.empty()) out += " [at " + node_path + "]";
  if (!hint.empty()) out += " (fix: " + hint + ")";
  if (!code.empty()) out += " [" + code + "]";
  return out;
}

void Diagnostics::error(std::string code, std::string message, SourceMark mark, std::string node_path,
                        std::string hint) {
  items.push_back({Severity::error, std::move(code), std::move(message), std::move(mark), std::move(node_path),
                   std::move(hint)});
}

void Diagnostics::warning(std::string code, std::string message, SourceMark mark, std::string node_path,
                          std::string hint) {
  items.push_back({Severity::warning, std::move(code), std::move(message), std::move(mark), std::move(node_path),
                   std::move(hint)});
}

void Diagnostics::append(const Diagnostics& other) {
  items.insert(items.end(), other.items.begin(), other.items.end());
}

bool Diagnostics::has_errors() const { return error_count() > 0; }

std::size_t Diagnostics::error_count() const {
  return static_cast<std::size_t>(
      std::count_if(items.begin(), items.end(), [](const Diagnostic& d) { return d.severity == Severity::error; }));
}

std::size_t Diagnostics::warning_count() const { return items.size() - error_count(); }

std::string Diagnostics::str() const {
  std::string out;
  for (const auto& d : items) out += d.str() + "\n";
  return out;
}

std::string Error::str() const {
  std::string out = message;
  if (!details.items.empty()) out += "\n" + details.str();
  return out;
}

}  // namespace mend::model
