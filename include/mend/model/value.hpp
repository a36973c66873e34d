#pragma once
// A parsed data document (YAML, JSON, a procedure's data literal) as a small tree that remembers where each
// value came from, so every reader can report file:line:column. One type for every reader of every module.
#include <mend/model/compact_list.hpp>
#include <mend/model/diagnostic.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace mend::model {

// Laid out for size (64 bytes): a large document is millions of these.
struct Value {
  enum class Kind : std::uint8_t { null, scalar, sequence, map };
  std::string text;                // scalar text as written (numbers and booleans too; escapes resolved)
  CompactList<Value> items;        // sequence items, or map values
  struct Key {
    std::string name;
    SourceMark mark;
  };
  CompactList<Key> keys;           // map keys, in written order (one per item; never repeated: readers refuse that)
  SourceMark mark;
  Kind kind = Kind::null;
  bool quoted = false;             // a quoted scalar (YAML or Python quotes, a JSON string): text, never a number

  [[nodiscard]] bool is_map() const { return kind == Kind::map; }
  [[nodiscard]] bool is_sequence() const { return kind == Kind::sequence; }
  [[nodiscard]] bool is_scalar() const { return kind == Kind::scalar; }
  [[nodiscard]] bool is_null() const { return kind == Kind::null; }
  // Map lookup; nullptr when absent or not a map.
  [[nodiscard]] const Value* find(std::string_view key) const;
  [[nodiscard]] bool has(std::string_view key) const { return find(key) != nullptr; }
  // A scalar written as a decimal number (finite, or YAML's .inf; quoted or not, as the cell formats take
  // "5" for 5); nullopt otherwise, NaN included.
  [[nodiscard]] std::optional<double> number() const;
  // A number without fraction or exponent.
  [[nodiscard]] bool is_integer() const;
  // A true/false scalar (also True/False/TRUE/FALSE, yes/no, on/off).
  [[nodiscard]] std::optional<bool> boolean() const;
  // A scalar that is text: quoted, or plain and neither a number nor a boolean.
  [[nodiscard]] bool is_string() const;
  [[nodiscard]] std::string_view kind_name() const;  // "a map", "a list", "a single value", "nothing (null)"
};

// The keys of one map being built, for the check that none is written twice: small maps are scanned, large
// ones indexed, so a hostile file with many keys costs linear time.
class KeyIndex {
 public:
  // The index of an earlier key of `map` equal to its last one, if any (call after each key is added).
  [[nodiscard]] std::optional<std::size_t> repeat_of(const Value& map);

 private:
  std::unordered_map<std::string, std::size_t> seen_;
};

// Builders for writers and tests.
Value scalar_value(std::string text, bool quoted, SourceMark mark = {});
Value map_value(SourceMark mark = {});
Value sequence_value(SourceMark mark = {});
// Gives back what a complete map or list reserved beyond its entries (up to half of a large tree's memory).
void fit(Value& container);
void put(Value& map, std::string key, Value v, SourceMark key_mark = {});

}  // namespace mend::model
