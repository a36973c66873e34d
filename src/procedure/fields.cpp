#include "fields.hpp"

#include <mend/model/number.hpp>

#include <cmath>

namespace mend::procedure::detail {

model::Error field_error(const Value& at, std::string code, std::string message, std::string hint) {
  return syntax_error(at.mark, std::move(code), std::move(message), std::move(hint));
}

Status only_keys(const Value& dict, std::initializer_list<std::string_view> allowed, std::string_view what) {
  for (std::size_t i = 0; i < dict.keys.size(); ++i) {
    const auto& key = dict.keys[i].name;
    bool ok = false;
    for (auto a : allowed) ok = ok || a == key;
    if (ok) continue;
    std::string list;
    for (auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
    return syntax_error(dict.keys[i].mark, "unknown-key",
                        "unknown key " + shown(key) + " in " + std::string(what), "use only: " + list);
  }
  return std::nullopt;
}

Status want_kind(const Value& v, Data kind, std::string_view what) {
  if (data_kind(v) == kind) return std::nullopt;
  return field_error(v, "wrong-type",
                     std::string(what) + " must be " + std::string(kind_name(kind)) + ", not " +
                         std::string(kind_name(data_kind(v))),
                     kind == Data::string ? "write it in quotes" : "see docs/procedures.md for the shape");
}

Status get_string(const Value& dict, std::string_view key, std::string& out, bool required, std::string_view what) {
  const Value* v = dict.find(key);
  if (!v || data_kind(*v) == Data::null) {
    if (!required) return std::nullopt;
    return field_error(dict, "missing-key", std::string(what) + " has no `" + std::string(key) + "`",
                       "add \"" + std::string(key) + "\": \"...\"");
  }
  if (auto bad = want_kind(*v, Data::string, "`" + std::string(key) + "` of " + std::string(what))) return bad;
  out = v->text;
  return std::nullopt;
}

Status get_number(const Value& dict, std::string_view key, std::optional<double>& out, std::string_view what) {
  const Value* v = dict.find(key);
  if (!v || data_kind(*v) == Data::null) return std::nullopt;
  if (data_kind(*v) != Data::number)
    return field_error(*v, "wrong-type",
                       "`" + std::string(key) + "` of " + std::string(what) + " must be a number of seconds, not " +
                           std::string(kind_name(data_kind(*v))),
                       "write it without quotes, e.g. \"" + std::string(key) + "\": 8");
  out = v->number();
  return std::nullopt;
}

Status get_position(const Value& dict, std::string_view key, std::optional<long long>& out, std::string_view what) {
  std::optional<double> d;
  if (auto bad = get_number(dict, key, d, what)) return bad;
  if (!d) return std::nullopt;
  if (!dict.find(key)->is_integer() || *d < 0 || *d > 1e9)
    return field_error(*dict.find(key), "bad-position", "`position` must be a whole number >= 0",
                       "give the 0-based index among the parent's children, or omit it");
  out = static_cast<long long>(*d);
  return std::nullopt;
}

Status get_name(const Value& v, std::string& out) {
  if (auto bad = want_kind(v, Data::string, "the procedure name")) return bad;
  if (!is_identifier(v.text))
    return field_error(v, "bad-name", "the procedure name " + shown(v.text) + " is not an identifier",
                       "use letters, digits and '_' (not first), at most 128 characters, e.g. recovery_screw_missing");
  out = v.text;
  return std::nullopt;
}

Status read_contingency(const Value& v, model::Contingency& out) {
  if (auto bad = want_kind(v, Data::dict, "`contingency`")) return bad;
  if (auto bad = only_keys(v, {"name", "category", "failed", "agent", "part", "description"}, "the contingency"))
    return bad;
  for (auto [key, field] : {std::pair{"name", &out.name}, std::pair{"failed", &out.failed},
                            std::pair{"agent", &out.agent}, std::pair{"part", &out.part},
                            std::pair{"description", &out.description}})
    if (auto bad = get_string(v, key, *field, false, "the contingency")) return bad;
  std::string category;
  if (auto bad = get_string(v, "category", category, false, "the contingency")) return bad;
  if (!category.empty()) {
    out.category = model::parse_category(category);
    if (!out.category)
      return field_error(*v.find("category"), "unknown-category", "unknown contingency category " + shown(category),
                         "use agent, task, motion, part or misc");
  }
  return std::nullopt;
}

Value contingency_value(const model::Contingency& c) {
  Value v = model::map_value();
  if (!c.name.empty()) put(v, "name", string_value(c.name));
  if (c.category) put(v, "category", string_value(std::string(model::to_string(*c.category))));
  if (!c.failed.empty()) put(v, "failed", string_value(c.failed));
  if (!c.agent.empty()) put(v, "agent", string_value(c.agent));
  if (!c.part.empty()) put(v, "part", string_value(c.part));
  if (!c.description.empty()) put(v, "description", string_value(c.description));
  return v;
}

Status read_agent_model(const Value& v, AddAgentModel& out) {
  if (auto bad = only_keys(v, {"op", "task", "agent", "duration"}, "add_agent_model")) return bad;
  if (auto bad = get_string(v, "task", out.task, true, "add_agent_model")) return bad;
  if (auto bad = get_string(v, "agent", out.agent, true, "add_agent_model")) return bad;
  return get_number(v, "duration", out.duration, "add_agent_model");
}

Status read_agent_state(const Value& v, SetAgentState& out) {
  if (auto bad = only_keys(v, {"op", "agent", "state", "until"}, "set_agent_state")) return bad;
  if (auto bad = get_string(v, "agent", out.agent, true, "set_agent_state")) return bad;
  if (auto bad = get_string(v, "state", out.state, true, "set_agent_state")) return bad;
  return get_number(v, "until", out.until, "set_agent_state");
}

namespace {

bool scalar(const Value& v) { return !v.is_sequence() && !v.is_map(); }

void write(const Value& v, int indent, int level, std::string& out) {
  const std::string pad(static_cast<std::size_t>(indent * (level + 1)), ' ');
  const std::string close_pad(static_cast<std::size_t>(indent * level), ' ');
  switch (data_kind(v)) {
    case Data::null: out += "null"; return;
    case Data::boolean: out += *v.boolean() ? "true" : "false"; return;
    case Data::number: out += model::exact_number(*v.number()); return;
    case Data::string: out += quote(v.text); return;
    case Data::list: {
      if (v.items.empty()) {
        out += "[]";
        return;
      }
      bool flat = true;
      for (const auto& i : v.items) flat = flat && scalar(i);
      out += "[";
      for (std::size_t i = 0; i < v.items.size(); ++i) {
        if (i) out += ",";
        out += flat ? (i ? " " : "") : "\n" + pad;
        write(v.items[i], indent, level + 1, out);
      }
      out += flat ? "]" : "\n" + close_pad + "]";
      return;
    }
    case Data::dict: {
      if (v.keys.empty()) {
        out += "{}";
        return;
      }
      bool flat = v.keys.size() <= 8;
      for (const auto& e : v.items) flat = flat && scalar(e);
      out += "{";
      for (std::size_t i = 0; i < v.keys.size(); ++i) {
        if (i) out += ",";
        out += flat ? (i ? " " : "") : "\n" + pad;
        out += quote(v.keys[i].name) + ": ";
        write(v.items[i], indent, level + 1, out);
      }
      out += flat ? "}" : "\n" + close_pad + "}";
      return;
    }
  }
}

}  // namespace

std::string to_json(const Value& v, int indent) {
  std::string out;
  write(v, indent, 0, out);
  return out + "\n";
}

Value string_value(std::string s) { return model::scalar_value(std::move(s), true); }
Value number_value(double d) { return model::scalar_value(model::exact_number(d), false); }

}  // namespace mend::procedure::detail
