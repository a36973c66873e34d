#include <mend/io/document.hpp>

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <fstream>
#include <sstream>

namespace mend::io {
namespace {

using model::Error;
using model::ErrorKind;
using model::SourceMark;

Error unreadable(std::string message, SourceMark mark, std::string code, std::string hint) {
  Error e;
  e.kind = ErrorKind::unreadable;
  e.message = message;
  e.details.error(std::move(code), std::move(message), std::move(mark), {}, std::move(hint));
  return e;
}

// 1-based line and column of a byte offset.
SourceMark mark_at(std::string_view text, std::size_t offset, const std::string& file) {
  SourceMark m{file, 1, 1};
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++m.line;
      m.column = 1;
    } else {
      ++m.column;
    }
  }
  return m;
}

// Offset of the first byte that is not well-formed UTF-8, or npos.
std::size_t first_invalid_utf8(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    std::size_t len = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
    if (len == 0 || i + len > s.size()) return i;
    std::uint32_t cp = len == 1 ? c : len == 2 ? c & 0x1F : len == 3 ? c & 0x0F : c & 0x07;
    for (std::size_t k = 1; k < len; ++k) {
      const auto d = static_cast<unsigned char>(s[i + k]);
      if ((d >> 6) != 0x2) return i;
      cp = (cp << 6) | (d & 0x3F);
    }
    // Overlong forms, surrogates and values past U+10FFFF are not UTF-8.
    if ((len == 2 && cp < 0x80) || (len == 3 && cp < 0x800) || (len == 4 && cp < 0x10000) || cp > 0x10FFFF ||
        (cp >= 0xD800 && cp <= 0xDFFF))
      return i;
    i += len;
  }
  return std::string_view::npos;
}

struct Budget {
  const DocumentLimits& limits;
  std::size_t values = 0;
};

// The limit errors are thrown inside the converters and caught at the parse boundary below.
struct LimitExceeded {
  std::string code;
  std::string message;
  SourceMark mark;
  std::string hint;
};

SourceMark yaml_mark(const YAML::Mark& m, const std::string& file) {
  if (m.is_null() || m.line < 0) return {file, 0, 0};
  return {file, m.line + 1, m.column + 1};
}

void count(Budget& budget, std::size_t depth, const SourceMark& mark) {
  if (depth > budget.limits.max_depth)
    throw LimitExceeded{"too-deep", "the document is nested more than " + std::to_string(budget.limits.max_depth) +
                            " levels deep",
                        mark, "flatten the structure"};
  if (++budget.values > budget.limits.max_values)
    throw LimitExceeded{"too-many-values", "the document has more than " + std::to_string(budget.limits.max_values) +
                            " values (after expanding aliases)",
                        mark, "split the file or remove repeated aliases"};
}

Value from_yaml(const YAML::Node& node, const std::string& file, const std::string& where, std::size_t depth,
                Budget& budget) {
  Value v;
  v.mark = yaml_mark(node.Mark(), file);
  v.where = where.empty() ? "/" : where;
  count(budget, depth, v.mark);
  switch (node.Type()) {
    case YAML::NodeType::Undefined:
    case YAML::NodeType::Null: v.kind = Value::Kind::null; break;
    case YAML::NodeType::Scalar:
      v.kind = Value::Kind::scalar;
      v.text = node.Scalar();
      v.quoted = node.Tag() == "!";
      break;
    case YAML::NodeType::Sequence: {
      v.kind = Value::Kind::sequence;
      std::size_t i = 0;
      for (const auto& item : node) {
        v.items.push_back(from_yaml(item, file, where + "/" + std::to_string(i), depth + 1, budget));
        ++i;
      }
      break;
    }
    case YAML::NodeType::Map:
      v.kind = Value::Kind::map;
      for (const auto& kv : node) {
        // Complex keys (maps as keys) are not part of any format here; their text is empty.
        std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string();
        v.key_marks.push_back(yaml_mark(kv.first.Mark(), file));
        v.items.push_back(from_yaml(kv.second, file, where + "/" + key, depth + 1, budget));
        v.keys.push_back(std::move(key));
      }
      break;
  }
  return v;
}

using Json = nlohmann::json;

// An iterator over the text that publishes how far nlohmann's lexer has read, so that SAX events
// (which carry no position) can be given a line and column.
struct CountingIterator {
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;
  const char* at = nullptr;
  const char** cursor = nullptr;
  reference operator*() const { return *at; }
  CountingIterator& operator++() {
    *cursor = ++at;
    return *this;
  }
  CountingIterator operator++(int) {
    CountingIterator before = *this;
    ++*this;
    return before;
  }
  bool operator==(const CountingIterator& other) const { return at == other.at; }
};

// Builds the Value tree straight from nlohmann's SAX events (no DOM, so order and positions are kept).
class JsonBuilder {
 public:
  JsonBuilder(std::string_view text, const std::string& file, Budget& budget, const char* const* cursor)
      : text_(text), file_(file), budget_(budget), cursor_(cursor) {
    line_starts_.push_back(0);
    for (std::size_t i = 0; i < text.size(); ++i)
      if (text[i] == '\n') line_starts_.push_back(i + 1);
  }

  bool null() { return scalar(Value::Kind::null, {}, false); }
  bool boolean(bool b) { return scalar(Value::Kind::scalar, b ? "true" : "false", false); }
  bool number_integer(Json::number_integer_t v) { return scalar(Value::Kind::scalar, std::to_string(v), false); }
  bool number_unsigned(Json::number_unsigned_t v) { return scalar(Value::Kind::scalar, std::to_string(v), false); }
  bool number_float(Json::number_float_t, const std::string& raw) { return scalar(Value::Kind::scalar, raw, false); }
  bool string(std::string& s) { return scalar(Value::Kind::scalar, std::move(s), true); }
  bool binary(Json::binary_t&) { return false; }  // JSON text has no binary values
  bool start_object(std::size_t) { return open(Value::Kind::map); }
  bool start_array(std::size_t) { return open(Value::Kind::sequence); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool key(std::string& k) {
    stack_.back()->keys.push_back(std::move(k));
    stack_.back()->key_marks.push_back(here());
    return true;
  }
  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& e) {
    error_position = position;
    error_message = e.what();
    return false;
  }

  Value root;
  std::size_t error_position = 0;
  std::string error_message;

 private:
  // The start of the token the lexer has just read: back over a lookahead delimiter, then to the token's start.
  model::SourceMark here() const {
    std::size_t end = static_cast<std::size_t>(*cursor_ - text_.data());
    std::size_t pos = end > 0 ? end - 1 : 0;
    auto delimiter = [&](char c) { return c == ',' || c == ':' || c == ']' || c == '}' || std::isspace(static_cast<unsigned char>(c)); };
    if (pos > 0 && delimiter(text_[pos]) && text_[pos] != ']' && text_[pos] != '}') --pos;
    if (text_[pos] == '"' && pos > 0) {
      std::size_t q = pos;
      while (q > 0) {
        --q;
        if (text_[q] != '"') continue;
        std::size_t slashes = 0;
        while (q >= slashes + 1 && text_[q - slashes - 1] == '\\') ++slashes;
        if (slashes % 2 == 0) break;
      }
      pos = q;
    } else if (text_[pos] != '{' && text_[pos] != '[' && text_[pos] != ']' && text_[pos] != '}') {
      while (pos > 0 && !delimiter(text_[pos - 1]) && text_[pos - 1] != '[' && text_[pos - 1] != '{') --pos;
    }
    auto line = std::upper_bound(line_starts_.begin(), line_starts_.end(), pos) - line_starts_.begin();
    return {file_, static_cast<int>(line), static_cast<int>(pos - line_starts_[static_cast<std::size_t>(line - 1)] + 1)};
  }

  Value& place() {
    Value* v = nullptr;
    std::string where;
    if (stack_.empty()) {
      v = &root;
    } else {
      Value& parent = *stack_.back();
      where = parent.where == "/" ? "" : parent.where;
      where += "/" + (parent.is_map() ? parent.keys.back() : std::to_string(parent.items.size()));
      parent.items.emplace_back();
      v = &parent.items.back();
    }
    v->mark = here();
    v->where = where.empty() ? "/" : where;
    count(budget_, stack_.size(), v->mark);
    return *v;
  }
  bool scalar(Value::Kind kind, std::string text, bool quoted) {
    Value& v = place();
    v.kind = kind;
    v.text = std::move(text);
    v.quoted = quoted;
    return true;
  }
  bool open(Value::Kind kind) {
    Value& v = place();
    v.kind = kind;
    stack_.push_back(&v);  // stays valid: siblings are only added after this value is closed
    return true;
  }
  bool close() {
    stack_.pop_back();
    return true;
  }

  std::string_view text_;
  const std::string& file_;
  Budget& budget_;
  const char* const* cursor_;
  std::vector<std::size_t> line_starts_;
  std::vector<Value*> stack_;
};

// Depth check on the raw JSON text before building anything: the Value tree's destructor is recursive.
std::optional<std::size_t> too_deep_json(std::string_view text, std::size_t max_depth) {
  std::size_t depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') ++i;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > max_depth) return i;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return std::nullopt;
}

}  // namespace

const Value* Value::find(std::string_view key) const {
  if (kind != Kind::map) return nullptr;
  for (std::size_t i = 0; i < keys.size(); ++i)
    if (keys[i] == key) return &items[i];
  return nullptr;
}

std::optional<double> Value::number() const {
  if (kind != Kind::scalar || text.empty()) return std::nullopt;
  const std::string& t = text;
  if (t == ".inf" || t == ".Inf" || t == "+.inf") return HUGE_VAL;
  if (t == "-.inf" || t == "-.Inf") return -HUGE_VAL;
  std::size_t used = 0;
  double d = 0;
  try {
    d = std::stod(t, &used);
  } catch (const std::exception&) {
    return std::nullopt;  // not a number, or out of double's range
  }
  if (used != t.size() || std::isnan(d)) return std::nullopt;
  // "0x10", "inf" and "nan" are accepted by stod but are not YAML/JSON numbers here.
  for (char c : t)
    if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == 'e' || c == 'E' || c == '+' || c == '-'))
      return std::nullopt;
  return d;
}

std::optional<bool> Value::boolean() const {
  if (kind != Kind::scalar) return std::nullopt;
  if (text == "true" || text == "True" || text == "TRUE" || text == "yes" || text == "on") return true;
  if (text == "false" || text == "False" || text == "FALSE" || text == "no" || text == "off") return false;
  return std::nullopt;
}

std::string_view Value::kind_name() const {
  switch (kind) {
    case Kind::null: return "nothing (null)";
    case Kind::scalar: return "a single value";
    case Kind::sequence: return "a list";
    case Kind::map: return "a map";
  }
  return "?";
}

model::SourceMark mark_of(const Value& v) { return v.mark; }

std::expected<Value, model::Error> parse_document(std::string_view text, Syntax syntax, const std::string& file,
                                                  const DocumentLimits& limits) {
  if (text.size() > limits.max_bytes)
    return std::unexpected(unreadable("the input is larger than the limit of " + std::to_string(limits.max_bytes) +
                                          " bytes",
                                      {file, 0, 0}, "too-large", "split it into smaller files"));
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);  // a UTF-8 byte-order mark is harmless
  if (auto bad = first_invalid_utf8(text); bad != std::string_view::npos)
    return std::unexpected(unreadable("the input is not UTF-8 text (byte 0x" +
                                          [&] {
                                            std::ostringstream os;
                                            os << std::hex << static_cast<int>(static_cast<unsigned char>(text[bad]));
                                            return os.str();
                                          }() +
                                          " at byte offset " + std::to_string(bad) + ")",
                                      mark_at(text, bad, file), "not-utf8", "save the file as UTF-8"));
  bool blank = true;
  for (char c : text)
    if (!std::isspace(static_cast<unsigned char>(c))) blank = false;
  if (blank)
    return std::unexpected(
        unreadable("the input is empty", {file, 0, 0}, "empty", "write a cell (see docs/cell-format.md)"));

  Budget budget{limits};
  try {
    if (syntax == Syntax::json) {
      if (auto at = too_deep_json(text, limits.max_depth))
        return std::unexpected(unreadable("the document is nested more than " + std::to_string(limits.max_depth) +
                                              " levels deep",
                                          mark_at(text, *at, file), "too-deep", "flatten the structure"));
      const char* cursor = text.data();
      JsonBuilder builder(text, file, budget, &cursor);
      const bool ok = Json::sax_parse(CountingIterator{text.data(), &cursor},
                                      CountingIterator{text.data() + text.size(), &cursor}, &builder);
      if (!ok) {
        // The position is the 1-based offset of the character where parsing stopped.
        std::string what = builder.error_message.empty() ? "syntax error" : builder.error_message;
        if (auto p = what.find("syntax error"); p != std::string::npos) what = what.substr(p);
        const std::size_t at = builder.error_position > 0 ? builder.error_position - 1 : 0;
        return std::unexpected(unreadable("JSON " + what, mark_at(text, at, file), "syntax",
                                          "fix the JSON syntax at this position"));
      }
      return std::move(builder.root);
    }
    YAML::Node root = YAML::Load(std::string(text));
    return from_yaml(root, file, "", 0, budget);
  } catch (const YAML::DeepRecursion& e) {
    // yaml-cpp's own guard (2000 levels) fires while parsing, before ours can; its message says "bad file".
    return std::unexpected(unreadable("the document is nested too deeply for the YAML parser (its depth guard stopped here)",
                                      yaml_mark(e.mark, file), "too-deep", "flatten the structure"));
  } catch (const YAML::ParserException& e) {
    return std::unexpected(unreadable("YAML " + (e.msg.empty() ? std::string("syntax error") : e.msg),
                                      yaml_mark(e.mark, file), "syntax", "fix the YAML syntax at this position"));
  } catch (const YAML::Exception& e) {
    return std::unexpected(
        unreadable("YAML error: " + e.msg, yaml_mark(e.mark, file), "syntax", "fix the YAML at this position"));
  } catch (const LimitExceeded& e) {
    return std::unexpected(unreadable(e.message, e.mark, e.code, e.hint));
  } catch (const std::bad_alloc&) {
    return std::unexpected(unreadable("not enough memory to read the input", {file, 0, 0}, "limit",
                                      "split it into smaller files"));
  }
}

std::expected<Value, model::Error> read_document(const std::filesystem::path& path, const DocumentLimits& limits) {
  const std::string file = path.string();
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status))
    return std::unexpected(unreadable("cannot read '" + file + "': no such file", {file, 0, 0}, "missing-file",
                                      "check the path"));
  if (std::filesystem::is_directory(status))
    return std::unexpected(unreadable("'" + file + "' is a directory, not a file", {file, 0, 0}, "not-a-file",
                                      "name the cell file inside it"));
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > limits.max_bytes)
    return std::unexpected(unreadable("'" + file + "' is " + std::to_string(size) + " bytes, more than the limit of " +
                                          std::to_string(limits.max_bytes),
                                      {file, 0, 0}, "too-large", "split it into smaller files"));
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return std::unexpected(unreadable("cannot open '" + file + "' for reading", {file, 0, 0}, "unreadable-file",
                                      "check the file's permissions"));
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad())
    return std::unexpected(
        unreadable("error while reading '" + file + "'", {file, 0, 0}, "unreadable-file", "check the file"));
  const Syntax syntax = path.extension() == ".json" ? Syntax::json : Syntax::yaml;
  auto doc = parse_document(buffer.str(), syntax, file, limits);
  if (!doc) doc.error().message = file + ": " + doc.error().message;
  return doc;
}

}  // namespace mend::io
