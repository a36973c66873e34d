#pragma once
// Problems found in data (files, procedures, LLM answers) are reported as diagnostics:
// each names where it is (file:line:column and/or node path) and how to fix it.
#include <optional>
#include <string>
#include <vector>

namespace mend::model {

// A place in a source file; line and column are 1-based, 0 when unknown.
struct SourceMark {
  std::string file;
  int line = 0;
  int column = 0;
  [[nodiscard]] bool known() const { return !file.empty() || line > 0; }
  [[nodiscard]] std::string str() const;  // "file:line:column", parts omitted when unknown
};

enum class Severity { error, warning };

struct Diagnostic {
  Severity severity = Severity::error;
  std::string code;       // stable machine-readable key, e.g. "duplicate-id"
  std::string message;    // what is wrong
  SourceMark mark;        // where, in the file
  std::string node_path;  // where, in the HTN ("root/sub/task"), empty if not about a node
  std::string hint;       // how to fix it
  [[nodiscard]] std::string str() const;  // one readable line: "file:3:5: error: ... [path] (hint: ...)"
};

struct Diagnostics {
  std::vector<Diagnostic> items;

  void error(std::string code, std::string message, SourceMark mark = {}, std::string node_path = {},
             std::string hint = {});
  void warning(std::string code, std::string message, SourceMark mark = {}, std::string node_path = {},
               std::string hint = {});
  void append(const Diagnostics& other);
  [[nodiscard]] bool has_errors() const;
  [[nodiscard]] std::size_t error_count() const;
  [[nodiscard]] std::size_t warning_count() const;
  [[nodiscard]] std::string str() const;  // one line per diagnostic
};

// The error type carried by std::expected across the library: a summary plus the details.
// `unreadable` = the input could not be read as data at all (missing file, syntax error, wrong types, limits);
// `invalid` = it was read but its content is wrong. The CLI maps them to exit codes 2 and 1.
enum class ErrorKind { invalid, unreadable };

struct Error {
  std::string message;
  Diagnostics details;
  ErrorKind kind = ErrorKind::invalid;
  [[nodiscard]] std::string str() const;
};

}  // namespace mend::model
