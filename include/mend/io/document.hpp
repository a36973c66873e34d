#pragma once
// A parsed YAML or JSON document as a small tree that remembers where each value came from,
// so every reader (cells, and anyone else's format) can report file:line:column. Reading guards
// against what a hostile or broken file can do: size, depth, alias blow-up, bad UTF-8, syntax.
#include <mend/model/diagnostic.hpp>

#include <cstddef>
#include <cstdint>
#include <expected>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mend::io {

struct Value {
  enum class Kind { null, scalar, sequence, map };
  Kind kind = Kind::null;
  std::string text;               // scalar text (JSON numbers and booleans as written)
  bool quoted = false;            // a quoted YAML scalar or a JSON string
  std::vector<Value> items;       // sequence items, or map values
  std::vector<std::string> keys;  // map keys (same order as items; repeats kept so readers can report them)
  std::vector<model::SourceMark> key_marks;
  model::SourceMark mark;
  std::string where;  // JSON-pointer-like path inside the document ("/htn/children/0"), always set

  [[nodiscard]] bool is_map() const { return kind == Kind::map; }
  [[nodiscard]] bool is_sequence() const { return kind == Kind::sequence; }
  [[nodiscard]] bool is_scalar() const { return kind == Kind::scalar; }
  [[nodiscard]] bool is_null() const { return kind == Kind::null; }
  // Map lookup (first key that matches); nullptr when absent or not a map.
  [[nodiscard]] const Value* find(std::string_view key) const;
  [[nodiscard]] bool has(std::string_view key) const { return find(key) != nullptr; }
  [[nodiscard]] std::optional<double> number() const;  // scalar that is a finite or infinite number
  [[nodiscard]] std::optional<bool> boolean() const;   // true/false (also yes/no, on/off)
  [[nodiscard]] std::string_view kind_name() const;    // "a map", "a list", "a scalar", "nothing"
};

enum class Syntax { yaml, json };

struct DocumentLimits {
  std::uintmax_t max_bytes = 64u << 20;  // 64 MiB
  std::size_t max_depth = 1000;          // nesting of maps/lists
  std::size_t max_values = 1'000'000;    // after alias expansion (a 10 MB cell has about 600 000)
};

// Parses text (file is used in marks). Errors are of kind `unreadable`, with the position when known.
std::expected<Value, model::Error> parse_document(std::string_view text, Syntax syntax, const std::string& file,
                                                  const DocumentLimits& limits = {});
// Reads a file: .json is JSON, anything else YAML. Missing, directory, too large, empty, non-UTF-8 and
// syntax errors are reported as `unreadable` errors naming the file.
std::expected<Value, model::Error> read_document(const std::filesystem::path& path,
                                                 const DocumentLimits& limits = {});

// Where a value is, for messages: its file:line:column when known, else file plus its path in the document.
[[nodiscard]] model::SourceMark mark_of(const Value& v);

}  // namespace mend::io
