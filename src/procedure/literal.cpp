#include "literal.hpp"

namespace mend::procedure::detail {

Data data_kind(const Value& v) {
  switch (v.kind) {
    case Value::Kind::null: return Data::null;
    case Value::Kind::sequence: return Data::list;
    case Value::Kind::map: return Data::dict;
    case Value::Kind::scalar: break;
  }
  if (v.quoted) return Data::string;
  if (v.boolean()) return Data::boolean;
  if (v.number()) return Data::number;
  return Data::string;
}

std::string_view kind_name(Data kind) {
  switch (kind) {
    case Data::null: return "null";
    case Data::boolean: return "a boolean";
    case Data::number: return "a number";
    case Data::string: return "a string";
    case Data::list: return "a list";
    case Data::dict: return "a dictionary";
  }
  return "a value";
}

namespace {

using Result = std::expected<Value, model::Error>;

// A YAML plain scalar: null, or text that data_kind reads as a boolean, number or string.
Value plain_scalar(const std::string& word, const model::SourceMark& mark) {
  if (word.empty() || word == "~" || word == "null" || word == "Null" || word == "NULL") {
    Value v;
    v.mark = mark;
    return v;
  }
  return model::scalar_value(word, false, mark);
}

// The dictionary's last key repeats the one at `first`: an error at the second, naming the first.
model::Error duplicate(const Value& dict, std::size_t first) {
  return syntax_error(dict.keys.back().mark, "duplicate-key",
                      "the key " + shown(dict.keys.back().name) + " appears twice in one dictionary (first at " +
                          dict.keys[first].mark.str() + ")",
                      "keep one of them");
}

// Recursive descent over JSON / Python literals. `pos` moves through `text`.
class LiteralReader {
 public:
  // yaml: inside block YAML, flow collections may hold plain (unquoted) keys and scalars.
  LiteralReader(std::string_view text, const Positions& positions, std::size_t pos, bool yaml = false)
      : text_(text), positions_(positions), pos_(pos), yaml_(yaml) {}

  Result value(std::size_t depth) {
    skip_blank();
    if (depth > InputLimits::max_depth)
      return fail("too-deep", "the data is nested more than " + std::to_string(InputLimits::max_depth) +
                                  " levels deep",
                  "a procedure tree is a few levels deep; flatten it");
    if (pos_ >= text_.size()) return fail("unexpected-end", "the data ends where a value was expected",
                                          "complete the value or close the open brackets");
    const char c = text_[pos_];
    Value v;
    v.mark = positions_.at(pos_);
    if (c == '{') return dict(depth, std::move(v));
    if (c == '[') return list(depth, std::move(v));
    if (c == '"' || c == '\'') {
      auto s = read_string(text_, pos_, positions_, false);
      if (!s) return std::unexpected(s.error());
      return model::scalar_value(std::move(*s), true, v.mark);
    }
    if (yaml_) return plain(std::move(v), false);
    const std::size_t start = pos_;
    if (read_number(text_, pos_))
      return model::scalar_value(std::string(text_.substr(start, pos_ - start)), false, v.mark);
    std::size_t end = pos_;
    while (end < text_.size() && is_name_char(text_[end])) ++end;
    const std::string_view word = text_.substr(pos_, end - pos_);
    if (word == "true" || word == "True" || word == "false" || word == "False") {
      v = model::scalar_value(std::string(word), false, v.mark);
    } else if (word == "null" || word == "None") {
      v.kind = Value::Kind::null;
    } else {
      return fail("unexpected-text",
                  "expected a value (string, number, list or dictionary) but found " +
                      shown(word.empty() ? text_.substr(pos_, 1) : word),
                  "quote text as 'text' or \"text\"; names, calls and expressions are not values");
    }
    pos_ = end;
    return v;
  }

  [[nodiscard]] std::size_t pos() const { return pos_; }

  void skip_blank() {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
        ++pos_;
      } else if (c == '#') {
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
      } else {
        break;
      }
    }
  }

  Result fail(std::string code, std::string message, std::string hint) const {
    return std::unexpected(syntax_error(positions_.at(pos_), std::move(code), std::move(message), std::move(hint)));
  }

 private:
  // A plain scalar inside a YAML flow collection: up to , ] } or a line end (and ':' for keys).
  Result plain(Value v, bool key) {
    const std::size_t start = pos_;
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == ',' || c == ']' || c == '}' || c == '\n' || c == '[' || c == '{') break;
      if (c == '#' && pos_ > start && text_[pos_ - 1] == ' ') break;
      if (c == ':' && (pos_ + 1 >= text_.size() || text_[pos_ + 1] == ' ' || text_[pos_ + 1] == ',' ||
                       text_[pos_ + 1] == '}' || text_[pos_ + 1] == '\n'))
        break;
      ++pos_;
    }
    std::string_view word = text_.substr(start, pos_ - start);
    while (!word.empty() && (word.back() == ' ' || word.back() == '\t' || word.back() == '\r')) word.remove_suffix(1);
    if (word.empty())
      return fail("unexpected-text", "expected a value but found " + shown(text_.substr(pos_, 1)),
                  "write a value, or quote it");
    if (word.size() > InputLimits::max_string_length)
      return fail("string-too-long", "the value is too long", "shorten it");
    if (key) return model::scalar_value(std::string(word), true, v.mark);
    return plain_scalar(std::string(word), v.mark);
  }

  Result dict(std::size_t depth, Value v) {
    v.kind = Value::Kind::map;
    model::KeyIndex keys;
    const std::size_t open = pos_++;
    while (true) {
      skip_blank();
      if (pos_ >= text_.size()) return unclosed(open, '}');
      if (text_[pos_] == '}') {
        ++pos_;
        return v;
      }
      if (text_[pos_] != '"' && text_[pos_] != '\'' && !yaml_)
        return fail("expected-key", "expected a quoted key or '}' but found " + shown(text_.substr(pos_, 1)),
                    "write keys in quotes, e.g. \"id\": \"x\"");
      const auto key_mark = positions_.at(pos_);
      std::expected<std::string, model::Error> key;
      if (text_[pos_] == '"' || text_[pos_] == '\'') {
        key = read_string(text_, pos_, positions_, false);
      } else {
        auto k = plain(Value{}, true);
        if (!k) return k;
        key = k->text;
      }
      if (!key) return std::unexpected(key.error());
      skip_blank();
      if (pos_ >= text_.size() || text_[pos_] != ':')
        return fail("expected-colon", "expected ':' after the key " + shown(*key), "write \"key\": value");
      ++pos_;
      auto item = value(depth + 1);
      if (!item) return item;
      model::put(v, std::move(*key), std::move(*item), key_mark);
      if (auto first = keys.repeat_of(v)) return std::unexpected(duplicate(v, *first));
      if (auto sep = separator('}', open); !sep) return std::unexpected(sep.error());
      else if (*sep) return v;
    }
  }

  Result list(std::size_t depth, Value v) {
    v.kind = Value::Kind::sequence;
    const std::size_t open = pos_++;
    while (true) {
      skip_blank();
      if (pos_ >= text_.size()) return unclosed(open, ']');
      if (text_[pos_] == ']') {
        ++pos_;
        return v;
      }
      if (v.items.size() >= InputLimits::max_operations)
        return fail("too-many-items", "a list has more than " + std::to_string(InputLimits::max_operations) +
                                          " items",
                    "a procedure is short; remove items");
      auto item = value(depth + 1);
      if (!item) return item;
      v.items.push_back(std::move(*item));
      if (auto sep = separator(']', open); !sep) return std::unexpected(sep.error());
      else if (*sep) return v;
    }
  }

  // After an item: ',' (more may follow) or the closing bracket (returns true).
  std::expected<bool, model::Error> separator(char close, std::size_t open) {
    skip_blank();
    if (pos_ >= text_.size()) return std::unexpected(unclosed(open, close).error());
    if (text_[pos_] == ',') {
      ++pos_;
      return false;
    }
    if (text_[pos_] == close) {
      ++pos_;
      return true;
    }
    return std::unexpected(syntax_error(positions_.at(pos_), "expected-separator",
                                        std::string("expected ',' or '") + close + "' but found " +
                                            shown(text_.substr(pos_, 1)),
                                        "separate items with commas and close every bracket"));
  }

  Result unclosed(std::size_t open, char close) const {
    return std::unexpected(syntax_error(positions_.at(open), "unbalanced-bracket",
                                        std::string("the '") + text_[open] + "' opened here is never closed",
                                        std::string("add the missing '") + close + "'"));
  }

  std::string_view text_;
  const Positions& positions_;
  std::size_t pos_;
  bool yaml_ = false;
};

// Block YAML: one mapping or sequence per indentation level. Lines are split first; flow values (and
// quoted scalars) are handed to LiteralReader / read_string on the original text so marks stay exact.
class YamlReader {
 public:
  YamlReader(std::string_view text, const Positions& positions) : text_(text), positions_(positions) {
    std::size_t start = 0;
    while (start <= text.size()) {
      std::size_t end = text.find('\n', start);
      if (end == std::string_view::npos) end = text.size();
      lines_.push_back({start, end});
      start = end + 1;
    }
  }

  Result document() {
    next_content(0);
    if (line_ >= lines_.size())
      return std::unexpected(syntax_error(positions_.at(0), "empty-input", "the text holds no data",
                                          "write the procedure tree"));
    auto v = block(0, indent_of(line_));
    if (!v) return v;
    next_content(0);
    if (line_ < lines_.size())
      return fail_at(first_char(line_), "unexpected-indent",
                     "this line is not part of the data above (its indentation does not match)",
                     "indent it like its siblings");
    return v;
  }

 private:
  struct Line {
    std::size_t begin, end;
  };

  Result block(std::size_t depth, std::size_t indent) {
    if (depth > InputLimits::max_depth)
      return fail_at(first_char(line_), "too-deep", "the data is nested too deeply", "flatten the tree");
    const std::size_t at = first_char(line_);
    if (is_item(at)) return sequence(depth, indent);
    return mapping(depth, indent);
  }

  Result sequence(std::size_t depth, std::size_t indent) {
    Value v = model::sequence_value(positions_.at(first_char(line_)));
    while (line_ < lines_.size() && indent_of(line_) == indent && is_item(first_char(line_))) {
      if (v.items.size() >= InputLimits::max_operations)
        return fail_at(first_char(line_), "too-many-items", "a list has too many items", "shorten it");
      std::size_t item = first_char(line_) + 1;
      while (item < lines_[line_].end && text_[item] == ' ') ++item;
      if (item >= content_end(line_)) {  // "-" alone: the item is the block below
        ++line_;
        next_content(depth);
        if (line_ >= lines_.size() || indent_of(line_) <= indent)
          return fail_at(first_char(line_ - 1), "empty-item", "the list item is empty", "write a value after '-'");
        auto child = block(depth + 1, indent_of(line_));
        if (!child) return child;
        v.items.push_back(std::move(*child));
      } else {
        // "- key: value" opens a mapping whose keys line up with `key`.
        const std::size_t column = item - lines_[line_].begin;
        auto child = looks_like_key(item) ? mapping_from(depth + 1, column, item) : inline_value(depth, item);
        if (!child) return child;
        v.items.push_back(std::move(*child));
      }
      next_content(depth);
    }
    return v;
  }

  Result mapping(std::size_t depth, std::size_t indent) {
    return mapping_from(depth, indent, first_char(line_));
  }

  // A mapping whose first key starts at `start` (inside line_), further keys at column `indent`.
  Result mapping_from(std::size_t depth, std::size_t indent, std::size_t start) {
    if (depth > InputLimits::max_depth)
      return fail_at(start, "too-deep", "the data is nested too deeply", "flatten the tree");
    Value v = model::map_value(positions_.at(start));
    model::KeyIndex keys;
    std::size_t at = start;
    while (true) {
      const auto key_mark = positions_.at(at);
      std::string key;
      std::size_t pos = at;
      if (text_[pos] == '"' || text_[pos] == '\'') {
        auto k = read_string(text_, pos, positions_, false);
        if (!k) return std::unexpected(k.error());
        key = std::move(*k);
      } else {
        while (pos < content_end(line_) && !(text_[pos] == ':' && is_key_end(pos))) ++pos;
        key = trim(text_.substr(at, pos - at));
      }
      if (pos >= content_end(line_) || text_[pos] != ':')
        return fail_at(at, "expected-colon", "expected 'key: value' but found " + shown(line_text(at)),
                       "write one 'key: value' per line, or '- item' for list items");
      ++pos;
      while (pos < content_end(line_) && text_[pos] == ' ') ++pos;
      Value child;
      if (pos >= content_end(line_)) {  // nested block below (or a sequence at the same indentation)
        ++line_;
        next_content(depth);
        if (line_ < lines_.size() &&
            (indent_of(line_) > indent || (indent_of(line_) == indent && is_item(first_char(line_))))) {
          auto c = block(depth + 1, indent_of(line_));
          if (!c) return c;
          child = std::move(*c);
        } else {
          child.mark = key_mark;  // "key:" with nothing: null
        }
      } else {
        auto c = inline_value(depth, pos);
        if (!c) return c;
        child = std::move(*c);
        next_content(depth);
      }
      model::put(v, std::move(key), std::move(child), key_mark);
      if (auto first = keys.repeat_of(v)) return std::unexpected(duplicate(v, *first));
      if (line_ >= lines_.size() || indent_of(line_) != indent || is_item(first_char(line_))) return v;
      at = first_char(line_);
    }
  }

  // A value that starts at `pos` on line_: flow collection, quoted or plain scalar. Moves past its line(s).
  Result inline_value(std::size_t depth, std::size_t pos) {
    const char c = text_[pos];
    if (c == '{' || c == '[' || c == '"' || c == '\'') {
      LiteralReader reader(text_, positions_, pos, true);
      auto v = reader.value(depth + 1);
      if (!v) return v;
      std::size_t end = reader.pos();
      // Only blanks or a comment may follow on the line where the value ended.
      while (end < text_.size() && (text_[end] == ' ' || text_[end] == '\t')) ++end;
      if (end < text_.size() && text_[end] != '\n' && text_[end] != '#' && text_[end] != '\r')
        return fail_at(end, "unexpected-text", "unexpected text after the value: " + shown(line_text(end)),
                       "put one value per key");
      while (line_ < lines_.size() && lines_[line_].end < end) ++line_;
      ++line_;
      return v;
    }
    if (c == '|' || c == '>' || c == '&' || c == '*' || c == '!')
      return fail_at(pos, "unsupported-yaml",
                     std::string("YAML block scalars, anchors, aliases and tags ('") + c + "') are not supported",
                     "write the value on one line, quoted if needed");
    const std::string word = trim(text_.substr(pos, content_end(line_) - pos));
    if (word.size() > InputLimits::max_string_length)
      return fail_at(pos, "string-too-long", "the value is too long", "shorten it");
    Value v = plain_scalar(word, positions_.at(pos));
    ++line_;
    return v;
  }

  // Skips blank and comment-only lines; tabs in indentation are refused as YAML does.
  void next_content(std::size_t) {
    while (line_ < lines_.size()) {
      const std::size_t at = first_char(line_);
      if (at < content_end(line_)) return;
      ++line_;
    }
  }

  [[nodiscard]] std::size_t first_char(std::size_t line) const {
    if (line >= lines_.size()) return text_.size();
    std::size_t i = lines_[line].begin;
    while (i < lines_[line].end && (text_[i] == ' ' || text_[i] == '\t' || text_[i] == '\r')) ++i;
    return i;
  }
  [[nodiscard]] std::size_t indent_of(std::size_t line) const { return first_char(line) - lines_[line].begin; }
  // End of the meaningful text on a line: before a comment ('#' at the start or after a blank) and blanks.
  [[nodiscard]] std::size_t content_end(std::size_t line) const {
    if (line >= lines_.size()) return text_.size();
    std::size_t end = lines_[line].end;
    char quote = 0;
    for (std::size_t i = lines_[line].begin; i < end; ++i) {
      const char c = text_[i];
      if (quote) {
        if (c == quote) quote = 0;
        else if (c == '\\') ++i;
      } else if (c == '"' || c == '\'') {
        if (i == lines_[line].begin || text_[i - 1] == ' ' || text_[i - 1] == '[' || text_[i - 1] == '{' ||
            text_[i - 1] == ',' || text_[i - 1] == ':' || text_[i - 1] == '-')
          quote = c;
      } else if (c == '#' && (i == lines_[line].begin || text_[i - 1] == ' ' || text_[i - 1] == '\t')) {
        end = i;
        break;
      }
    }
    while (end > lines_[line].begin &&
           (text_[end - 1] == ' ' || text_[end - 1] == '\t' || text_[end - 1] == '\r'))
      --end;
    return end;
  }
  [[nodiscard]] bool is_item(std::size_t at) const {
    return at < text_.size() && text_[at] == '-' && (at + 1 >= text_.size() || text_[at + 1] == ' ' ||
                                                     text_[at + 1] == '\n' || text_[at + 1] == '\r');
  }
  [[nodiscard]] bool is_key_end(std::size_t pos) const {
    return pos + 1 >= content_end(line_) || text_[pos + 1] == ' ';
  }
  [[nodiscard]] bool looks_like_key(std::size_t at) const {
    if (text_[at] == '{' || text_[at] == '[') return false;
    std::size_t pos = at;
    if (text_[at] == '"' || text_[at] == '\'') {
      std::size_t p = at;
      if (!read_string(text_, p, positions_, false)) return false;
      return p < content_end(line_) && text_[p] == ':' && is_key_end(p);
    }
    for (; pos < content_end(line_); ++pos)
      if (text_[pos] == ':' && is_key_end(pos)) return true;
    return false;
  }
  [[nodiscard]] std::string_view line_text(std::size_t at) const {
    std::size_t end = text_.find('\n', at);
    return text_.substr(at, (end == std::string_view::npos ? text_.size() : end) - at);
  }
  static std::string trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
    return std::string(s);
  }
  Result fail_at(std::size_t at, std::string code, std::string message, std::string hint) const {
    return std::unexpected(syntax_error(positions_.at(at), std::move(code), std::move(message), std::move(hint)));
  }

  std::string_view text_;
  const Positions& positions_;
  std::vector<Line> lines_;
  std::size_t line_ = 0;
};

}  // namespace

std::expected<Value, model::Error> parse_data(std::string_view text, const SourceInfo& source) {
  Positions positions(text, source);
  if (auto bad = check_input(text, positions)) return std::unexpected(*bad);
  LiteralReader probe(text, positions, 0);
  probe.skip_blank();
  if (probe.pos() < text.size() && (text[probe.pos()] == '{' || text[probe.pos()] == '[')) {
    auto v = probe.value(0);
    if (!v) return v;
    probe.skip_blank();
    if (probe.pos() < text.size())
      return probe.fail("trailing-text", "unexpected text after the end of the data",
                        "remove it, or put everything inside one list or dictionary");
    return v;
  }
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\t' && (i == 0 || text[i - 1] == '\n'))
      return std::unexpected(syntax_error(positions.at(i), "tab-indent", "YAML indentation must use spaces",
                                          "replace the tab with spaces"));
  }
  YamlReader reader(text, positions);
  return reader.document();
}

}  // namespace mend::procedure::detail
