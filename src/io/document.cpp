#include <mend/io/document.hpp>
#include <mend/model/text_input.hpp>

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <iterator>
#include <istream>
#include <streambuf>
#include <system_error>
#include <thread>
#include <unordered_map>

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

struct Budget {
  const DocumentLimits& limits;
  std::size_t values = 0;
  std::size_t from_aliases = 0;
};

// The limit and structure errors are thrown inside the builders and caught at the parse boundary below.
struct LimitExceeded {
  std::string code;
  std::string message;
  SourceMark mark;
  std::string hint;
};

SourceMark yaml_mark(const YAML::Mark& m, const model::FileName& file) {
  if (m.is_null() || m.line < 0) return {file, 0, 0};
  return {file, m.line + 1, m.column + 1};
}

std::string too_many_values(const Budget& budget) {
  std::string message = "the document has more than " + std::to_string(budget.limits.max_values) + " values";
  if (budget.from_aliases > 0)
    message += " (" + std::to_string(budget.from_aliases) + " of them copies made by expanding aliases)";
  return message;
}

void check_depth(const DocumentLimits& limits, std::size_t depth, const SourceMark& mark) {
  if (depth > limits.max_depth)
    throw LimitExceeded{"too-deep", "the document is nested more than " + std::to_string(limits.max_depth) +
                            " levels deep",
                        mark, "flatten the structure"};
}

// Counts `added` values at `depth` (0 = the root) as they arrive, so limits hold before memory is spent.
void count(Budget& budget, std::size_t depth, const SourceMark& mark, std::size_t added = 1) {
  check_depth(budget.limits, depth, mark);
  budget.values += added;
  if (budget.values > budget.limits.max_values)
    throw LimitExceeded{"too-many-values", too_many_values(budget), mark,
                        budget.from_aliases > 0 ? "split the file or remove repeated aliases" : "split the file"};
}

LimitExceeded duplicate_key(const Value& map, std::size_t first) {
  const std::string& key = map.keys.back().name;
  const std::string shown = key.size() > 60 ? key.substr(0, 60) + "..." : key;
  return {"duplicate-key",
          "the key '" + shown + "' appears twice in one map (first at " + map.keys[first].mark.str() + ")",
          map.keys.back().mark, "keep one of the two entries"};
}

// The first of two passes over a document: how many entries each map and list holds, in the order they
// open. The building pass reserves each container's entries once from it, so the tree is built at its
// final size: no container grows by copying, which for a list of millions would need twice its memory.
// Stops counting (leaving later containers to grow as they fill) once the document passes the value limit.
class EntryCounts {
 public:
  explicit EntryCounts(std::size_t max_values) : max_values_(max_values) {}
  struct Full {};  // thrown to end the first pass early

  void node() {
    if (++nodes_ > max_values_) throw Full{};
    if (!open_.empty()) ++entries_[open_.back()];
  }
  void start() {
    node();
    open_.push_back(entries_.size());
    entries_.push_back(0);
  }
  void end() { open_.pop_back(); }
  [[nodiscard]] std::size_t depth() const { return open_.size(); }
  void skip_next() { ++next_; }  // a container that is not built
  // Reserves the next container's entries (maps count keys and values: half are entries).
  void reserve_next(Value& container) {
    const std::size_t i = next_++;
    if (i >= entries_.size()) return;
    const std::size_t n = container.is_map() ? (entries_[i] + 1) / 2 : entries_[i];
    container.items.reserve(n);
    if (container.is_map()) container.keys.reserve(n);
  }

 private:
  std::size_t max_values_;
  std::size_t nodes_ = 0;
  std::vector<std::uint32_t> entries_;
  std::vector<std::size_t> open_;
  std::size_t next_ = 0;
};

// Checks the depth limit as the builder would, so that a deep document stops here with our message rather
// than at yaml-cpp's own guard.
class YamlCounter : public YAML::EventHandler {
 public:
  YamlCounter(EntryCounts& counts, const DocumentLimits& limits, const model::FileName& file)
      : counts_(counts), limits_(limits), file_(file) {}
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override { counts_.node(); }
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override { counts_.node(); }
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override { counts_.node(); }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    start(mark);
  }
  void OnSequenceEnd() override { counts_.end(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    start(mark);
  }
  void OnMapEnd() override { counts_.end(); }

 private:
  void start(const YAML::Mark& mark) {
    check_depth(limits_, counts_.depth(), yaml_mark(mark, file_));
    counts_.start();
  }
  EntryCounts& counts_;
  const DocumentLimits& limits_;
  const model::FileName& file_;
};

// Builds the value tree straight from yaml-cpp's parser events: no YAML::Node tree is ever built, so the
// memory used is the value tree's own, and limits are checked as each value arrives.
class YamlBuilder : public YAML::EventHandler {
 public:
  YamlBuilder(const std::string& file, Budget& budget, EntryCounts& counts)
      : file_(file), budget_(budget), counts_(counts) {}  // one shared name

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    Value v;
    v.mark = yaml_mark(mark, file_);
    add(std::move(v), anchor, 1);
  }
  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                const std::string& text) override {
    // yaml-cpp tags plain scalars "?" and quoted ones "!".
    add(model::scalar_value(text, tag == "!", yaml_mark(mark, file_)), anchor, 1);
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    const SourceMark at = yaml_mark(mark, file_);
    auto it = anchors_.find(anchor);
    if (it == anchors_.end())
      throw LimitExceeded{"alias-cycle", "this alias refers to a value that contains it", at,
                          "an alias may only repeat a value that is complete before it"};
    if (skip_.nodes > 0) return add(Value{}, 0, 0);
    budget_.from_aliases += it->second.values;
    if (!waiting_for_key()) count(budget_, frames_.size(), at, it->second.values);  // before the copy is made
    add(Value(it->second.value), 0, 0);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(model::sequence_value(yaml_mark(mark, file_)), anchor);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open(model::map_value(yaml_mark(mark, file_)), anchor);
  }
  void OnMapEnd() override { close(); }

  Value root;
  std::optional<LimitExceeded> deferred;

 private:
  struct Frame {
    Value* value;
    YAML::anchor_t anchor;
    std::size_t values_before;  // the budget's count when it opened: its size is the difference at the end
    bool want_key = true;       // maps: the next node is a key
    model::KeyIndex keys;
  };
  struct Anchored {
    Value value;
    std::size_t values;
  };

  // Places a complete value (a scalar, null or an alias's copy) where the parse is.
  void add(Value v, YAML::anchor_t anchor, std::size_t values) {
    if (skipping(false)) return;
    if (anchor != 0) anchors_.insert_or_assign(anchor, Anchored{v, values});
    if (took_as_key(v)) return;
    count(budget_, frames_.size(), v.mark, values);
    slot() = std::move(v);
  }
  void open(Value v, YAML::anchor_t anchor) {
    if (skipping(true)) return counts_.skip_next();
    if (waiting_for_key()) {
      counts_.skip_next();
      complex_key(v);
      skip_ = {1, 2};  // this key (now open) and its value
      return;
    }
    count(budget_, frames_.size(), v.mark);
    const std::size_t before = budget_.values - 1;
    Value& placed = slot();
    placed = std::move(v);
    counts_.reserve_next(placed);
    frames_.push_back({&placed, anchor, before});
  }
  void close() {
    if (skip_.nodes > 0) {
      if (--skip_.depth == 0) --skip_.nodes;
      return;
    }
    Frame& f = frames_.back();
    model::fit(*f.value);
    if (f.anchor != 0) anchors_.insert_or_assign(f.anchor, Anchored{*f.value, budget_.values - f.values_before});
    frames_.pop_back();
  }
  [[nodiscard]] bool waiting_for_key() const {
    return !frames_.empty() && frames_.back().value->is_map() && frames_.back().want_key;
  }
  // In a map waiting for a key, `v` is that key: it is recorded and checked against the map's other keys.
  bool took_as_key(const Value& v) {
    if (!waiting_for_key()) return false;
    if (!v.is_scalar()) {  // a null or an alias of a map or list
      complex_key(v);
      skip_ = {0, 1};  // its value
      return true;
    }
    Frame& f = frames_.back();
    Value& map = *f.value;
    map.keys.push_back({v.text, v.mark});
    if (auto first = f.keys.repeat_of(map)) throw duplicate_key(map, *first);
    f.want_key = false;
    return true;
  }
  // A key that is not a single value is reported once the parse has ended without a syntax error (a truncated
  // file can look like one); its entry is skipped meanwhile.
  void complex_key(const Value& key) {
    if (!deferred)
      deferred = LimitExceeded{"complex-key", "a map key must be a single value, not " + std::string(key.kind_name()),
                               key.mark, "write the key as plain text"};
  }
  // While an entry is skipped: consumes one event (`opens`: a map or list starts) and says so.
  bool skipping(bool opens) {
    if (skip_.nodes == 0) return false;
    if (opens) ++skip_.depth;
    else if (skip_.depth == 0) --skip_.nodes;
    return true;
  }

  // Where the next value goes: the root, a new sequence item, or the value of the map's last key.
  Value& slot() {
    if (frames_.empty()) return root;
    Frame& f = frames_.back();
    f.want_key = true;
    f.value->items.emplace_back();  // a parent grows only after this child is complete: pointers stay valid
    return f.value->items.back();
  }

  struct Skip {
    std::size_t depth = 0;  // maps/lists open inside the skipped nodes
    std::size_t nodes = 0;  // nodes still to skip at this level
  };
  const model::FileName file_;
  Budget& budget_;
  EntryCounts& counts_;
  Skip skip_;
  std::vector<Frame> frames_;
  std::unordered_map<YAML::anchor_t, Anchored> anchors_;
};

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
  JsonBuilder(std::string_view text, const std::string& file, Budget& budget, EntryCounts& counts,
              const char* const* cursor)
      : text_(text), file_(file), budget_(budget), counts_(counts), cursor_(cursor) {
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
    Value& map = *stack_.back();
    map.keys.push_back({std::move(k), here()});
    if (auto first = key_index_.back().repeat_of(map)) throw duplicate_key(map, *first);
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
    auto mark = here();
    count(budget_, stack_.size(), mark);
    Value* v = &root;
    if (!stack_.empty()) {
      stack_.back()->items.emplace_back();
      v = &stack_.back()->items.back();
    }
    v->mark = std::move(mark);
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
    counts_.reserve_next(v);
    stack_.push_back(&v);  // stays valid: siblings are only added after this value is closed
    key_index_.emplace_back();
    return true;
  }
  bool close() {
    model::fit(*stack_.back());
    stack_.pop_back();
    key_index_.pop_back();
    return true;
  }

  std::string_view text_;
  const model::FileName file_;
  Budget& budget_;
  EntryCounts& counts_;
  const char* const* cursor_;
  std::vector<std::size_t> line_starts_;
  std::vector<Value*> stack_;
  std::vector<model::KeyIndex> key_index_;  // one per open container (unused for lists)
};

// The first pass over JSON (see EntryCounts); a syntax error ends it, and the building pass reports it.
struct JsonCounter {
  EntryCounts& counts;
  bool null() { return node(); }
  bool boolean(bool) { return node(); }
  bool number_integer(Json::number_integer_t) { return node(); }
  bool number_unsigned(Json::number_unsigned_t) { return node(); }
  bool number_float(Json::number_float_t, const std::string&) { return node(); }
  bool string(std::string&) { return node(); }
  bool binary(Json::binary_t&) { return false; }
  bool start_object(std::size_t) { return counts.start(), true; }
  bool start_array(std::size_t) { return counts.start(), true; }
  bool end_object() { return counts.end(), true; }
  bool end_array() { return counts.end(), true; }
  bool key(std::string&) { return true; }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) { return false; }
  bool node() { return counts.node(), true; }
};

// A read-only stream over text the caller keeps: yaml-cpp reads a stream, and a string stream would copy it.
struct TextBuffer : std::streambuf {
  explicit TextBuffer(std::string_view text) {
    char* at = const_cast<char*>(text.data());  // only read: no put area is set
    setg(at, at, at + text.size());
  }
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

std::expected<Value, model::Error> parse_document(std::string_view text, Syntax syntax, const std::string& file,
                                                  const DocumentLimits& limits) {
  if (text.size() > limits.max_bytes)
    return std::unexpected(unreadable("the input is larger than the limit of " + std::to_string(limits.max_bytes) +
                                          " bytes",
                                      {file, 0, 0}, "too-large", "split it into smaller files"));
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);  // a UTF-8 byte-order mark is harmless
  if (auto bad = model::plain_text_error(text, file)) return std::unexpected(std::move(*bad));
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
                                          model::mark_at(text, *at, file), "too-deep", "flatten the structure"));
      EntryCounts counts(limits.max_values);
      try {
        JsonCounter counter{counts};
        (void)Json::sax_parse(text.begin(), text.end(), &counter);
      } catch (const EntryCounts::Full&) {
      }
      const char* cursor = text.data();
      JsonBuilder builder(text, file, budget, counts, &cursor);
      const bool ok = Json::sax_parse(CountingIterator{text.data(), &cursor},
                                      CountingIterator{text.data() + text.size(), &cursor}, &builder);
      if (!ok) {
        // The position is the 1-based offset of the character where parsing stopped.
        std::string what = builder.error_message.empty() ? "syntax error" : builder.error_message;
        if (auto p = what.find("syntax error"); p != std::string::npos) what = what.substr(p);
        const std::size_t at = builder.error_position > 0 ? builder.error_position - 1 : 0;
        return std::unexpected(unreadable("JSON " + what, model::mark_at(text, at, file), "syntax",
                                          "fix the JSON syntax at this position"));
      }
      return std::move(builder.root);
    }
    EntryCounts counts(limits.max_values);
    try {
      TextBuffer first(text);
      std::istream in(&first);
      YAML::Parser parser(in);
      const model::FileName name(file);
      YamlCounter counter(counts, limits, name);
      parser.HandleNextDocument(counter);
    } catch (const EntryCounts::Full&) {
    }
    TextBuffer second(text);
    std::istream in(&second);
    YAML::Parser parser(in);
    YamlBuilder builder(file, budget, counts);
    parser.HandleNextDocument(builder);
    if (builder.deferred) throw *builder.deferred;
    return std::move(builder.root);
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
                                      "give mend more memory (a higher `ulimit -v`) or split the input into "
                                      "smaller files"));
  }
}

std::expected<Value, model::Error> read_document(const std::filesystem::path& path, const DocumentLimits& limits) {
  const std::string file = path.string();
  auto text = model::read_input_text(file, limits.max_bytes);
  if (!text) return std::unexpected(std::move(text.error()));
  return parse_read_text(*text, path, limits);
}

std::expected<Value, model::Error> parse_read_text(const std::string& text, const std::filesystem::path& path,
                                                   const DocumentLimits& limits) {
  if (text.size() < (1u << 20)) return parse_file_text(text, path, limits);
  // A large document is parsed on a thread of its own, so that the tree and the parser's scratch memory are
  // taken from an allocator arena of their own: once the tree is freed, that arena is empty and its pages
  // can go back to the system, instead of being pinned by whatever the caller built in the meantime.
  std::optional<std::expected<Value, model::Error>> parsed;
  try {
    std::thread([&] { parsed = parse_file_text(text, path, limits); }).join();
  } catch (const std::system_error&) {
    // No thread to be had (no memory left for its stack): parse here, sharing the caller's arena.
    return parse_file_text(text, path, limits);
  }
  return std::move(*parsed);
}

std::expected<Value, model::Error> parse_file_text(std::string_view text, const std::filesystem::path& path,
                                                   const DocumentLimits& limits) {
  const std::string file = path.string();
  const Syntax syntax = path.extension() == ".json" ? Syntax::json : Syntax::yaml;
  auto doc = parse_document(text, syntax, file, limits);
  if (!doc) doc.error().message = file + ": " + doc.error().message;
  return doc;
}

}  // namespace mend::io
