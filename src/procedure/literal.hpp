#pragma once
// A data literal with positions (the value tree every reader shares): the common ground of the tree and ops
// syntaxes. Read from JSON, a Python
// literal (single quotes, True/False/None, trailing commas, # comments) or block YAML (the subset the
// authors' contingency_policies.yaml uses: mappings, sequences, plain and quoted scalars, inline flow
// collections). Hand-written: nothing is evaluated.
#include "text.hpp"

#include <mend/model/value.hpp>

#include <expected>
#include <string>
#include <vector>

namespace mend::procedure::detail {

using Value = model::Value;  // the one source-positioned value tree (model/value.hpp)

// What a procedure's data value is, as the tree and ops syntaxes read it: a quoted scalar is a string, an
// unquoted one a number or a boolean when it reads as one (true/false, also yes/no and on/off, as in cells).
enum class Data { null, boolean, number, string, list, dict };
[[nodiscard]] Data data_kind(const Value& v);
[[nodiscard]] std::string_view kind_name(Data);

// Chooses the reader: text starting with `{` or `[` (after blanks and comments) is a literal, anything
// else block YAML.
std::expected<Value, model::Error> parse_data(std::string_view text, const SourceInfo& source);

}  // namespace mend::procedure::detail
