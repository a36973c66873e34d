// The ops syntax: JSON operations, the shape the published JSON Schema describes (grammar.cpp):
//   {"name": ..., "contingency": {...}, "operations": [{"op": "add_node", ...}, ...]}
// A bare list of operations is one unnamed procedure ("recovery"); a list of such objects is several.
#include "fields.hpp"

#include <mend/procedure/syntax.hpp>

namespace mend::procedure {
namespace {

using namespace detail;

Status operation(const Value& v, std::size_t index, Operation& out) {
  const std::string what = "operation " + std::to_string(index + 1);
  if (auto bad = want_kind(v, Data::dict, what)) return bad;
  std::string method;
  if (auto bad = get_string(v, "op", method, true, what)) return bad;
  out.mark = v.mark;
  if (method == "add_node") {
    if (auto bad = only_keys(v, {"op", "parent", "id", "type", "agent", "duration", "position"}, what)) return bad;
    AddNode a;
    if (const Value* p = v.find("parent"); p && data_kind(*p) != Data::null) {
      if (auto bad = want_kind(*p, Data::string, "`parent` of " + what)) return bad;
      a.parent.name = p->text;
    } else {
      a.parent.planning_node = true;  // absent or null: the planning node
    }
    if (auto bad = get_string(v, "id", a.id, true, what)) return bad;
    if (auto bad = get_string(v, "type", a.type, true, what)) return bad;
    std::string agent;
    if (auto bad = get_string(v, "agent", agent, false, what)) return bad;
    if (const Value* ag = v.find("agent"); ag && data_kind(*ag) != Data::null) a.agent = agent;
    if (auto bad = get_number(v, "duration", a.duration, what)) return bad;
    if (auto bad = get_position(v, "position", a.position, what)) return bad;
    out.op = std::move(a);
  } else if (method == "add_agent_model") {
    AddAgentModel a;
    if (auto bad = read_agent_model(v, a)) return bad;
    out.op = std::move(a);
  } else if (method == "set_agent_state") {
    SetAgentState a;
    if (auto bad = read_agent_state(v, a)) return bad;
    out.op = std::move(a);
  } else {
    return field_error(*v.find("op"), "unknown-method", "unknown operation " + shown(method) + " in " + what,
                       "use add_node, add_agent_model or set_agent_state");
  }
  return std::nullopt;
}

Status operations(const Value& list, Procedure& p) {
  if (auto bad = want_kind(list, Data::list, "`operations`")) return bad;
  for (std::size_t i = 0; i < list.items.size(); ++i) {
    Operation op;
    if (auto bad = operation(list.items[i], i, op)) return bad;
    p.operations.push_back(std::move(op));
  }
  return std::nullopt;
}

Status procedure(const Value& v, Procedure& p) {
  if (auto bad = want_kind(v, Data::dict, "a procedure")) return bad;
  if (auto bad = only_keys(v, {"name", "contingency", "operations"}, "a procedure")) return bad;
  p.mark = v.mark;
  p.name = "recovery";
  if (const Value* n = v.find("name"); n && data_kind(*n) != Data::null)
    if (auto bad = get_name(*n, p.name)) return bad;
  if (const Value* c = v.find("contingency"); c && data_kind(*c) != Data::null)
    if (auto bad = read_contingency(*c, p.contingency)) return bad;
  const Value* ops = v.find("operations");
  if (!ops)
    return field_error(v, "missing-key", "the procedure has no `operations`",
                       "add \"operations\": [{\"op\": \"add_node\", ...}]");
  return operations(*ops, p);
}

Value operation_value(const Operation& op) {
  Value v = model::map_value();
  put(v, "op", string_value(std::string(op.method())));
  if (const auto* a = std::get_if<AddNode>(&op.op)) {
    if (!a->parent.planning_node) put(v, "parent", string_value(a->parent.name));
    put(v, "id", string_value(a->id));
    put(v, "type", string_value(a->type));
    if (a->agent) put(v, "agent", string_value(*a->agent));
    if (a->duration) put(v, "duration", number_value(*a->duration));
    if (a->position) put(v, "position", number_value(static_cast<double>(*a->position)));
  } else if (const auto* m = std::get_if<AddAgentModel>(&op.op)) {
    put(v, "task", string_value(m->task));
    put(v, "agent", string_value(m->agent));
    if (m->duration) put(v, "duration", number_value(*m->duration));
  } else if (const auto* s = std::get_if<SetAgentState>(&op.op)) {
    put(v, "agent", string_value(s->agent));
    put(v, "state", string_value(s->state));
    if (s->until) put(v, "until", number_value(*s->until));
  }
  return v;
}

}  // namespace

std::expected<std::vector<Procedure>, model::Error> parse_ops(std::string_view text, const SourceInfo& source) {
  auto data = parse_data(text, source);
  if (!data) return std::unexpected(data.error());
  std::vector<Procedure> out;
  if (data_kind(*data) == Data::dict) {
    Procedure p;
    if (auto bad = procedure(*data, p)) return std::unexpected(*bad);
    out.push_back(std::move(p));
  } else if (data_kind(*data) == Data::list && !data->items.empty() && data_kind(data->items[0]) == Data::dict &&
             data->items[0].find("operations")) {
    for (const auto& item : data->items) {
      Procedure p;
      if (auto bad = procedure(item, p)) return std::unexpected(*bad);
      for (const auto& earlier : out)
        if (earlier.name == p.name)
          return std::unexpected(field_error(item, "duplicate-procedure", "the procedure '" + p.name + "' appears twice",
                                             "give each procedure its own name"));
      out.push_back(std::move(p));
    }
  } else if (data_kind(*data) == Data::list) {
    Procedure p;
    p.name = "recovery";
    p.mark = data->mark;
    if (auto bad = operations(*data, p)) return std::unexpected(*bad);
    out.push_back(std::move(p));
  } else {
    return std::unexpected(field_error(*data, "wrong-type", "ops must be a JSON object or list, not " +
                                                                std::string(kind_name(data_kind(*data))),
                                       "write {\"name\": ..., \"operations\": [...]}"));
  }
  return out;
}

std::string print_ops(const std::vector<Procedure>& procedures) {
  Value list = model::sequence_value();
  for (const auto& p : procedures) {
    Value v = model::map_value();
    put(v, "name", string_value(p.name));
    if (!p.contingency.empty()) put(v, "contingency", contingency_value(p.contingency));
    Value ops = model::sequence_value();
    for (const auto& op : p.operations) ops.items.push_back(operation_value(op));
    put(v, "operations", std::move(ops));
    list.items.push_back(std::move(v));
  }
  if (list.items.size() == 1) return to_json(list.items[0]);
  return to_json(list);
}

}  // namespace mend::procedure
