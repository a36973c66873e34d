#pragma once
// Reading a YAML or JSON document into the value tree, guarded against what a hostile or broken file can
// do: size (checked while reading), depth and value count (checked while parsing, so memory stays in
// proportion to the input), alias blow-up, duplicate keys, bad UTF-8, syntax.
#include <mend/model/diagnostic.hpp>
#include <mend/model/value.hpp>

#include <cstddef>
#include <cstdint>
#include <expected>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mend::io {

using Value = model::Value;  // the one source-positioned value tree (model/value.hpp)

enum class Syntax { yaml, json };

struct DocumentLimits {
  std::uintmax_t max_bytes = 64u << 20;  // 64 MiB
  // Nesting of maps/lists, the same for YAML and JSON so that what one reader takes the other takes too (a
  // cell written as YAML reads back): yaml-cpp stops at 500 nested nodes whatever its style, so a little less.
  // An HTN level is two (its map and its children's list): about 239 HTN levels; real HTNs are a few dozen.
  std::size_t max_depth = 480;
  std::size_t max_values = 4'000'000;    // aliases expanded (a 200 000-node cell has about 1.2 million)
};

// Parses text (file is used in marks). Errors are of kind `unreadable`, with the position when known; a key
// written twice in one map (at any level) is an error naming both places.
std::expected<Value, model::Error> parse_document(std::string_view text, Syntax syntax, const std::string& file,
                                                  const DocumentLimits& limits = {});
// Reads a file ("-" is standard input): .json is JSON, anything else YAML. Missing, directory, too large
// (whatever the file is: device, pipe, FIFO), empty, non-UTF-8 and syntax errors are `unreadable` errors
// naming the file.
std::expected<Value, model::Error> read_document(const std::filesystem::path& path,
                                                 const DocumentLimits& limits = {});

// The same for a file's text already read: the syntax from the path, errors prefixed with it.
std::expected<Value, model::Error> parse_file_text(std::string_view text, const std::filesystem::path& path,
                                                   const DocumentLimits& limits = {});

// The same for text read with model::read_input_text, as read_document parses it (a large text on a thread
// of its own, so that its tree's memory can go back to the system once freed).
std::expected<Value, model::Error> parse_read_text(const std::string& text, const std::filesystem::path& path,
                                                   const DocumentLimits& limits = {});

// Where a value is, for messages: its file:line:column.
[[nodiscard]] inline model::SourceMark mark_of(const Value& v) { return v.mark; }

}  // namespace mend::io
