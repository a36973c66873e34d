#pragma once
// Reading procedure fields out of a data Value (tree and ops syntaxes share these rules and messages).
#include "literal.hpp"

#include <mend/procedure/procedure.hpp>

#include <initializer_list>

namespace mend::procedure::detail {

using Status = std::optional<model::Error>;  // empty = fine

model::Error field_error(const Value& at, std::string code, std::string message, std::string hint);

// Every key of `dict` must be one of `allowed`; `what` names the object in the message.
Status only_keys(const Value& dict, std::initializer_list<std::string_view> allowed, std::string_view what);
Status want_kind(const Value& v, Data kind, std::string_view what);
Status get_string(const Value& dict, std::string_view key, std::string& out, bool required, std::string_view what);
Status get_number(const Value& dict, std::string_view key, std::optional<double>& out, std::string_view what);
Status get_position(const Value& dict, std::string_view key, std::optional<long long>& out, std::string_view what);
Status get_name(const Value& v, std::string& out);  // a procedure name (identifier)

Status read_contingency(const Value& v, model::Contingency& out);
Value contingency_value(const model::Contingency& c);  // empty dict when nothing is known

Status read_agent_model(const Value& v, AddAgentModel& out);
Status read_agent_state(const Value& v, SetAgentState& out);

// JSON text of a value; `indent` spaces per level, dicts and lists of scalars kept on one line when short.
std::string to_json(const Value& v, int indent = 2);
Value string_value(std::string s);
Value number_value(double d);
using model::put;

}  // namespace mend::procedure::detail
