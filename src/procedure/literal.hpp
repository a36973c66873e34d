#pragma once
// A data literal with positions: the common ground of the tree and ops syntaxes. Read from JSON, a Python
// literal (single quotes, True/False/None, trailing commas, # comments) or block YAML (the subset the
// authors' contingency_policies.yaml uses: mappings, sequences, plain and quoted scalars, inline flow
// collections). Hand-written: nothing is evaluated.
#include "text.hpp"

#include <expected>
#include <string>
#include <vector>

namespace mend::procedure::detail {

struct Value {
  enum class Kind { null, boolean, number, string, list, dict };
  Kind kind = Kind::null;
  bool boolean = false;
  double number = 0;
  bool integer = false;
  std::string text;  // string value
  std::vector<Value> items;
  std::vector<std::string> keys;  // dict keys, in written order
  std::vector<Value> values;      // dict values, one per key
  std::vector<model::SourceMark> key_marks;             // one per entry
  model::SourceMark mark;

  [[nodiscard]] const Value* get(std::string_view key) const;
};

[[nodiscard]] std::string_view kind_name(Value::Kind);

// Chooses the reader: text starting with `{` or `[` (after blanks and comments) is a literal, anything
// else block YAML.
std::expected<Value, model::Error> parse_data(std::string_view text, const SourceInfo& source);

}  // namespace mend::procedure::detail
