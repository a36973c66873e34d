#include "text.hpp"

#include <mend/model/text_input.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace mend::procedure::detail {

Positions::Positions(std::string_view text, const SourceInfo& source) : text_(text), source_(source) {
  line_starts_.push_back(0);
  for (std::size_t i = 0; i < text.size(); ++i)
    if (text[i] == '\n') line_starts_.push_back(i + 1);
}

model::SourceMark Positions::at(std::size_t offset) const {
  offset = std::min(offset, text_.size());
  auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
  std::size_t line = static_cast<std::size_t>(it - line_starts_.begin());  // 1-based
  std::size_t column = offset - line_starts_[line - 1] + 1;
  return {source_.file, static_cast<int>(line) + source_.first_line - 1,
          static_cast<int>(column) + source_.column_shift};
}

model::Error syntax_error(const model::SourceMark& mark, std::string code, std::string message, std::string hint) {
  model::Error error;
  error.kind = model::ErrorKind::unreadable;
  error.message = (mark.known() ? mark.str() + ": " : std::string()) + message;
  error.details.error(std::move(code), std::move(message), mark, {}, std::move(hint));
  return error;
}

std::optional<model::Error> check_input(std::string_view text, const Positions& positions) {
  if (text.size() > InputLimits::max_bytes)
    return syntax_error(positions.at(0), "input-too-large",
                        "the procedure text has " + std::to_string(text.size()) + " bytes, more than the limit of " +
                            std::to_string(InputLimits::max_bytes),
                        "a procedure is a short list of edits; split it or remove what is not a procedure");
  if (const std::size_t bad = model::first_invalid_utf8(text); bad != std::string_view::npos) {
    char hex[4];
    std::snprintf(hex, sizeof hex, "%02x", static_cast<unsigned>(static_cast<unsigned char>(text[bad])));
    return syntax_error(positions.at(bad), "not-utf8", "the text is not UTF-8 (byte 0x" + std::string(hex) + ")",
                        "save the procedure as UTF-8");
  }
  std::size_t line_start = 0;
  for (std::size_t i = 0; i <= text.size(); ++i) {
    if (i < text.size() && text[i] == '\0')
      return syntax_error(positions.at(i), "nul-byte", "the text contains a NUL byte",
                          "remove the NUL byte; procedures are plain UTF-8 text");
    if (i == text.size() || text[i] == '\n') {
      if (i - line_start > InputLimits::max_line_length)
        return syntax_error(positions.at(line_start), "line-too-long",
                            "the line is " + std::to_string(i - line_start) + " characters long, more than " +
                                std::to_string(InputLimits::max_line_length),
                            "break the line inside parentheses or brackets, or shorten its strings");
      line_start = i + 1;
    }
  }
  return std::nullopt;
}

namespace {

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

void append_utf8(std::string& out, unsigned code) {
  if (code < 0x80) {
    out += static_cast<char>(code);
  } else if (code < 0x800) {
    out += static_cast<char>(0xC0 | (code >> 6));
    out += static_cast<char>(0x80 | (code & 0x3F));
  } else {
    out += static_cast<char>(0xE0 | (code >> 12));
    out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (code & 0x3F));
  }
}

}  // namespace

std::expected<std::string, model::Error> read_string(std::string_view text, std::size_t& pos,
                                                     const Positions& positions, bool allow_triple) {
  const std::size_t start = pos;
  const char q = text[pos];
  const bool triple = allow_triple && text.substr(pos, 3) == std::string(3, q);
  pos += triple ? 3 : 1;
  std::string out;
  while (true) {
    if (pos >= text.size() || (!triple && text[pos] == '\n'))
      return std::unexpected(syntax_error(
          positions.at(start), "unterminated-string", "the string that starts here has no closing " +
                                                          std::string(triple ? 3 : 1, q),
          std::string("close the string with ") + q + " on the same line; a string cannot span lines"));
    const char c = text[pos];
    if (triple ? text.substr(pos, 3) == std::string(3, q) : c == q) {
      pos += triple ? 3 : 1;
      return out;
    }
    if (out.size() >= InputLimits::max_string_length)
      return std::unexpected(syntax_error(positions.at(start), "string-too-long",
                                          "the string is longer than " +
                                              std::to_string(InputLimits::max_string_length) + " characters",
                                          "use a shorter id or description"));
    if (c != '\\') {
      out += c;
      ++pos;
      continue;
    }
    if (pos + 1 >= text.size()) {  // a backslash at the very end: unterminated
      pos = text.size();
      continue;
    }
    const char e = text[pos + 1];
    pos += 2;
    switch (e) {
      case '\\': out += '\\'; break;
      case '\'': out += '\''; break;
      case '"': out += '"'; break;
      case '/': out += '/'; break;
      case 'n': out += '\n'; break;
      case 't': out += '\t'; break;
      case 'r': out += '\r'; break;
      case 'b': out += '\b'; break;
      case 'f': out += '\f'; break;
      case 'u': {
        unsigned code = 0;
        for (int k = 0; k < 4; ++k) {
          int h = pos < text.size() ? hex_value(text[pos]) : -1;
          if (h < 0)
            return std::unexpected(syntax_error(positions.at(pos), "bad-escape",
                                                "\\u must be followed by four hexadecimal digits",
                                                "write the character itself or \\u00XX"));
          code = code * 16 + static_cast<unsigned>(h);
          ++pos;
        }
        if (code == 0)
          return std::unexpected(syntax_error(positions.at(pos - 6), "nul-byte", "the string contains \\u0000",
                                              "remove the NUL character"));
        // A lone UTF-16 surrogate is no character: its UTF-8 form would be invalid text.
        if (code >= 0xD800 && code <= 0xDFFF)
          return std::unexpected(syntax_error(positions.at(pos - 6), "not-utf8",
                                              "\\u escapes of UTF-16 surrogates (D800-DFFF) are not characters",
                                              "write the character itself (the text is UTF-8)"));
        append_utf8(out, code);
        break;
      }
      default:
        return std::unexpected(syntax_error(positions.at(pos - 2), "bad-escape",
                                            std::string("unknown escape \\") + e + " in a string",
                                            "use \\\\, \\', \\\", \\n, \\t or \\uXXXX"));
    }
  }
}

std::optional<NumberLiteral> read_number(std::string_view text, std::size_t& pos) {
  std::size_t i = pos;
  if (i < text.size() && (text[i] == '-' || text[i] == '+')) ++i;
  std::size_t digits = i;
  while (i < text.size() && text[i] >= '0' && text[i] <= '9') ++i;
  bool integer = true;
  if (i < text.size() && text[i] == '.') {
    integer = false;
    ++i;
    while (i < text.size() && text[i] >= '0' && text[i] <= '9') ++i;
  }
  if (i == digits || (i == digits + 1 && !integer)) return std::nullopt;  // no digit at all
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    std::size_t e = i + 1;
    if (e < text.size() && (text[e] == '-' || text[e] == '+')) ++e;
    std::size_t exp_digits = e;
    while (e < text.size() && text[e] >= '0' && text[e] <= '9') ++e;
    if (e > exp_digits) {
      integer = false;
      i = e;
    }
  }
  std::string literal(text.substr(pos, i - pos));
  if (!literal.empty() && literal[0] == '+') literal.erase(0, 1);
  double value = 0;
  auto [end, ec] = std::from_chars(literal.data(), literal.data() + literal.size(), value);
  if (ec != std::errc() || end != literal.data() + literal.size() || !std::isfinite(value)) return std::nullopt;
  pos = i;
  return NumberLiteral{value, integer};
}

std::string quote(std::string_view text) {
  std::string out = "\"";
  for (char c : text) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          const char* hex = "0123456789abcdef";
          out += "\\u00";
          out += hex[(c >> 4) & 0xF];
          out += hex[c & 0xF];
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string shown(std::string_view text) {
  constexpr std::size_t limit = 40;
  std::string out = "'";
  out += text.size() > limit ? std::string(text.substr(0, limit)) + "..." : std::string(text);
  return out + "'";
}

}  // namespace mend::procedure::detail
