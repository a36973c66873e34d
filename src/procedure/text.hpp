#pragma once
// Pieces shared by the procedure parsers and printers: input limits, source positions, string and
// number literals. Internal to src/procedure.
#include <mend/model/diagnostic.hpp>
#include <mend/procedure/syntax.hpp>

#include <expected>
#include <optional>
#include <string>
#include <string_view>

namespace mend::procedure::detail {

// Maps byte offsets of a text to marks in the original file.
class Positions {
 public:
  Positions(std::string_view text, const SourceInfo& source);
  [[nodiscard]] model::SourceMark at(std::size_t offset) const;
  [[nodiscard]] const SourceInfo& source() const { return source_; }

 private:
  std::string_view text_;
  SourceInfo source_;
  std::vector<std::size_t> line_starts_;
};

// A parse error (ErrorKind::unreadable) with one diagnostic.
model::Error syntax_error(const model::SourceMark& mark, std::string code, std::string message, std::string hint);

// Size, UTF-8, NUL bytes and line length, checked before any parser looks at the text.
std::optional<model::Error> check_input(std::string_view text, const Positions& positions);

// Reads a quoted string starting at text[pos] (' or ", or a triple-quoted form when allow_triple);
// backslash escapes \\ \' \" \n \t \r \0 \uXXXX. On success pos is just past the closing quote.
std::expected<std::string, model::Error> read_string(std::string_view text, std::size_t& pos,
                                                     const Positions& positions, bool allow_triple);

// Reads a decimal number (optional sign, fraction, exponent) at text[pos]; empty when there is none.
struct NumberLiteral {
  double value = 0;
  bool integer = false;  // no fraction or exponent
};
std::optional<NumberLiteral> read_number(std::string_view text, std::size_t& pos);

// Double-quoted with JSON escapes (also valid Python).
std::string quote(std::string_view text);

[[nodiscard]] inline bool is_name_start(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
[[nodiscard]] inline bool is_name_char(char c) { return is_name_start(c) || (c >= '0' && c <= '9'); }

// "'x'" for messages, the text cut to a readable length.
std::string shown(std::string_view text);

}  // namespace mend::procedure::detail
