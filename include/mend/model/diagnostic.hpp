#pragma once
// Problems found in data (files, procedures, LLM answers) are reported as diagnostics:
// each names where it is (file:line:column and/or node path) and how to fix it.
#include <compare>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mend::model {

// A file's name as marks hold it: an index into a table of the process's file names, so that the million
// marks of a large document cost four bytes each for it. Names are kept for the process's lifetime (a
// process reads few distinct files); equal names have equal indices.
class FileName {
 public:
  FileName() = default;
  FileName(std::string_view name);
  FileName(const std::string& name) : FileName(std::string_view(name)) {}
  FileName(const char* name) : FileName(std::string_view(name)) {}
  [[nodiscard]] const std::string& str() const;
  operator const std::string&() const { return str(); }
  [[nodiscard]] bool empty() const { return id_ == 0; }
  friend bool operator==(const FileName& a, const FileName& b) { return a.id_ == b.id_; }
  friend std::strong_ordering operator<=>(const FileName& a, const FileName& b) { return a.str() <=> b.str(); }

 private:
  std::uint32_t id_ = 0;  // 0: no file
};

// A place in a source file; line and column are 1-based, 0 when unknown.
struct SourceMark {
  FileName file;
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
  std::size_t count = 1;  // how many findings saying the same this one stands for (Diagnostics::summarised)
  // One readable line: "file:3:5: error: ... [at path] (fix: ...) [code]", then "(N times)" when count > 1.
  [[nodiscard]] std::string str() const;
};

struct Diagnostics {
  std::vector<Diagnostic> items;

  void error(std::string code, std::string message, SourceMark mark = {}, std::string node_path = {},
             std::string hint = {});
  void warning(std::string code, std::string message, SourceMark mark = {}, std::string node_path = {},
               std::string hint = {});
  void append(const Diagnostics& other);
  [[nodiscard]] bool has_errors() const;
  [[nodiscard]] std::size_t error_count() const;  // findings, each counted `count` times
  [[nodiscard]] std::size_t warning_count() const;
  // What to show a reader: findings that say the same (severity, code, message and hint; only the place
  // differs, as for the copies of an aliased subtree) become the first of them with their count, and after
  // `per_code` lines of one code the rest of that code become one line counting them.
  [[nodiscard]] Diagnostics summarised(std::size_t per_code = 50) const;
  [[nodiscard]] std::string str() const;  // one line per diagnostic of summarised()
};

// A piece of input quoted in a message, kept to one short line whatever the input holds: at most
// `max_bytes` of it (cut at a UTF-8 character boundary, then "..." and the full size), control characters
// written as escapes (\n, \t, \0, \x1b).
[[nodiscard]] std::string excerpt(std::string_view text, std::size_t max_bytes = 60);

// The error type carried by std::expected across the library: a summary plus the details.
// `unreadable` = the input could not be read as data at all (missing file, syntax error, wrong types, limits);
// `invalid` = it was read but its content is wrong; `unwritable` = an output could not be written (or would
// replace an input). The CLI maps them to exit codes 1 (invalid) and 2.
enum class ErrorKind { invalid, unreadable, unwritable };

struct Error {
  std::string message;
  Diagnostics details;
  ErrorKind kind = ErrorKind::invalid;
  [[nodiscard]] std::string str() const;
};

}  // namespace mend::model
