// The tree syntax: the paper's dictionary baseline, one nested node dictionary per procedure, as in the
// authors' contingency_policies.yaml:
//   name: {policy: {id, type, agent, children: [...]}, contingency: {...}, agent_models: [...], agent_states: [...]}
// Read from JSON, a Python literal or block YAML (literal.hpp). A node's `agent` may be a list: the first agent
// goes on the node, each further one becomes an add_agent_model with the node's duration.
#include "fields.hpp"

#include <mend/procedure/syntax.hpp>

#include <map>

namespace mend::procedure {
namespace {

using namespace detail;

struct TreeReader {
  std::vector<Operation> nodes;
  std::vector<Operation> extra_models;  // from agent lists, after every node

  Status node(const Value& v, const NodeRef& parent, bool root, std::size_t depth) {
    if (depth > InputLimits::max_depth)
      return field_error(v, "too-deep", "the tree is nested too deeply", "flatten the procedure");
    if (auto bad = want_kind(v, Data::dict, "a tree node")) return bad;
    if (auto bad = only_keys(v, {"id", "type", "agent", "duration", "position", "parent", "children"}, "a tree node"))
      return bad;
    if (nodes.size() + extra_models.size() >= InputLimits::max_operations)
      return field_error(v, "too-many-operations", "the tree has too many nodes", "split the procedure");
    AddNode a;
    a.parent = parent;
    if (const Value* p = v.find("parent"); p && data_kind(*p) != Data::null) {
      if (!root)
        return field_error(*p, "misplaced-parent", "only a top node of the policy may name its `parent`",
                           "remove `parent`: a nested node's parent is the node it is written in");
      if (auto bad = want_kind(*p, Data::string, "`parent`")) return bad;
      a.parent = NodeRef{p->text, false};
    }
    if (auto bad = get_string(v, "id", a.id, true, "a tree node")) return bad;
    if (auto bad = get_string(v, "type", a.type, true, "the tree node " + shown(a.id))) return bad;
    if (auto bad = get_number(v, "duration", a.duration, "the tree node " + shown(a.id))) return bad;
    if (auto bad = get_position(v, "position", a.position, "the tree node " + shown(a.id))) return bad;
    std::vector<std::string> agents;
    if (const Value* ag = v.find("agent"); ag && data_kind(*ag) != Data::null) {
      if (data_kind(*ag) == Data::string) {
        agents.push_back(ag->text);
      } else if (data_kind(*ag) == Data::list && !ag->items.empty()) {
        for (const auto& item : ag->items) {
          if (auto bad = want_kind(item, Data::string, "an agent of " + shown(a.id))) return bad;
          agents.push_back(item.text);
        }
      } else {
        return field_error(*ag, "wrong-type", "`agent` of " + shown(a.id) + " must be a string or a non-empty list",
                           "write \"agent\": \"r1\" or \"agent\": [\"r1\", \"H\"]");
      }
    }
    if (!agents.empty()) a.agent = agents.front();
    Operation op{a, v.mark};
    nodes.push_back(std::move(op));
    for (std::size_t k = 1; k < agents.size(); ++k)
      extra_models.push_back({AddAgentModel{a.id, agents[k], a.duration}, v.find("agent")->items[k].mark});
    if (const Value* children = v.find("children"); children && data_kind(*children) != Data::null) {
      if (auto bad = want_kind(*children, Data::list, "`children` of " + shown(a.id))) return bad;
      for (const auto& child : children->items)
        if (auto bad = node(child, NodeRef{a.id, false}, false, depth + 1)) return bad;
    }
    return std::nullopt;
  }
};

std::string name_from_id(std::string_view id) {
  std::string out;
  for (char c : id) out += is_name_char(c) ? c : '_';
  if (out.empty() || !is_name_start(out[0])) out = "recovery_" + out;
  return out.substr(0, 128);
}

Status entry(const std::string& name, const model::SourceMark& key_mark, const Value& v, Procedure& p) {
  p.name = name;
  p.mark = key_mark;
  if (!is_identifier(name))
    return syntax_error(key_mark, "bad-name", "the procedure name " + shown(name) + " is not an identifier",
                        "use letters, digits and '_' (not first), at most 128 characters");
  if (auto bad = want_kind(v, Data::dict, "the procedure " + shown(name))) return bad;
  const Value* policy = &v;
  if (!v.find("id")) {  // {policy: ..., contingency: ...}; a bare node is accepted as the policy itself
    if (auto bad = only_keys(v, {"policy", "contingency", "agent_models", "agent_states"}, "the procedure " + shown(name)))
      return bad;
    policy = v.find("policy");
    if (!policy)
      return field_error(v, "missing-key", "the procedure " + shown(name) + " has no `policy`",
                         "add policy: {id: ..., type: ..., children: [...]}");
    if (const Value* c = v.find("contingency"); c && data_kind(*c) != Data::null)
      if (auto bad = read_contingency(*c, p.contingency)) return bad;
  }
  TreeReader reader;
  const NodeRef planning{{}, true};
  if (data_kind(*policy) == Data::list) {
    for (const auto& root : policy->items)
      if (auto bad = reader.node(root, planning, true, 0)) return bad;
  } else if (auto bad = reader.node(*policy, planning, true, 0)) {
    return bad;
  }
  p.operations = std::move(reader.nodes);
  p.operations.insert(p.operations.end(), reader.extra_models.begin(), reader.extra_models.end());
  if (policy == &v) return std::nullopt;
  if (const Value* models = v.find("agent_models"); models && data_kind(*models) != Data::null) {
    if (auto bad = want_kind(*models, Data::list, "`agent_models`")) return bad;
    for (const auto& m : models->items) {
      if (auto bad = want_kind(m, Data::dict, "an agent model")) return bad;
      AddAgentModel a;
      if (auto bad = read_agent_model(m, a)) return bad;
      p.operations.push_back({a, m.mark});
    }
  }
  if (const Value* states = v.find("agent_states"); states && data_kind(*states) != Data::null) {
    if (auto bad = want_kind(*states, Data::list, "`agent_states`")) return bad;
    for (const auto& s : states->items) {
      if (auto bad = want_kind(s, Data::dict, "an agent state")) return bad;
      SetAgentState a;
      if (auto bad = read_agent_state(s, a)) return bad;
      p.operations.push_back({a, s.mark});
    }
  }
  if (p.operations.size() > InputLimits::max_operations)
    return field_error(v, "too-many-operations", "the procedure has too many operations", "split it");
  return std::nullopt;
}

Value node_value(const AddNode& a) {
  Value v = model::map_value();
  put(v, "id", string_value(a.id));
  put(v, "type", string_value(a.type));
  if (a.agent) put(v, "agent", string_value(*a.agent));
  if (a.duration) put(v, "duration", number_value(*a.duration));
  if (a.position) put(v, "position", number_value(static_cast<double>(*a.position)));
  return v;
}

Value procedure_value(const Procedure& p) {
  // Nodes become a forest: an add_node goes under the latest earlier add_node with its parent's id.
  std::vector<Value> values;
  std::vector<std::vector<std::size_t>> children;
  std::vector<std::size_t> roots;
  std::map<std::string, std::size_t> latest;
  Value models = model::sequence_value(), states = model::sequence_value();
  for (const auto& op : p.operations) {
    if (const auto* a = std::get_if<AddNode>(&op.op)) {
      const std::size_t index = values.size();
      values.push_back(node_value(*a));
      children.emplace_back();
      auto parent = a->parent.planning_node ? latest.end() : latest.find(a->parent.name);
      if (parent != latest.end()) {
        children[parent->second].push_back(index);
      } else {
        if (!a->parent.planning_node) put(values.back(), "parent", string_value(a->parent.name));
        roots.push_back(index);
      }
      latest[a->id] = index;
    } else if (const auto* m = std::get_if<AddAgentModel>(&op.op)) {
      Value v = model::map_value();
      put(v, "task", string_value(m->task));
      put(v, "agent", string_value(m->agent));
      if (m->duration) put(v, "duration", number_value(*m->duration));
      models.items.push_back(std::move(v));
    } else if (const auto* s = std::get_if<SetAgentState>(&op.op)) {
      Value v = model::map_value();
      put(v, "agent", string_value(s->agent));
      put(v, "state", string_value(s->state));
      if (s->until) put(v, "until", number_value(*s->until));
      states.items.push_back(std::move(v));
    }
  }
  // Build bottom-up: a child always comes after its parent in `values`.
  for (std::size_t i = values.size(); i-- > 0;) {
    if (children[i].empty()) continue;
    Value list = model::sequence_value();
    for (std::size_t c : children[i]) list.items.push_back(std::move(values[c]));
    put(values[i], "children", std::move(list));
  }
  Value entry = model::map_value();
  if (!p.contingency.empty()) put(entry, "contingency", contingency_value(p.contingency));
  const bool single = roots.size() == 1 && !values[roots[0]].find("parent");
  if (single) {
    put(entry, "policy", std::move(values[roots[0]]));
  } else {
    Value list = model::sequence_value();
    for (std::size_t r : roots) list.items.push_back(std::move(values[r]));
    put(entry, "policy", std::move(list));
  }
  if (!models.items.empty()) put(entry, "agent_models", std::move(models));
  if (!states.items.empty()) put(entry, "agent_states", std::move(states));
  return entry;
}

}  // namespace

std::expected<std::vector<Procedure>, model::Error> parse_tree(std::string_view text, const SourceInfo& source) {
  auto data = parse_data(text, source);
  if (!data) return std::unexpected(data.error());
  std::vector<Procedure> out;
  if (data_kind(*data) != Data::dict)
    return std::unexpected(field_error(*data, "wrong-type", "a procedure tree must be a dictionary, not " +
                                                                std::string(kind_name(data_kind(*data))),
                                       "write {name: {policy: {id, type, children}}} or a single node {id, type, ...}"));
  if (data->find("id")) {  // a single bare node
    Procedure p;
    const Value* id = data->find("id");
    if (auto bad = entry(name_from_id(data_kind(*id) == Data::string ? id->text : ""), data->mark, *data, p))
      return std::unexpected(*bad);
    out.push_back(std::move(p));
    return out;
  }
  if (data->keys.empty())
    return std::unexpected(field_error(*data, "no-procedure", "the tree holds no procedure",
                                       "write {name: {policy: {id, type, children}}}"));
  for (std::size_t i = 0; i < data->keys.size(); ++i) {  // keys are unique: parse_data refuses repeats
    Procedure p;
    if (auto bad = entry(data->keys[i].name, data->keys[i].mark, data->items[i], p))
      return std::unexpected(*bad);
    out.push_back(std::move(p));
  }
  return out;
}

std::string print_tree(const std::vector<Procedure>& procedures) {
  auto print_once = [](const std::vector<Procedure>& list) {
    Value top = model::map_value();
    for (const auto& p : list) put(top, p.name, procedure_value(p));
    return to_json(top);
  };
  std::string once = print_once(procedures);
  // A node added before its parent is printed apart and reads back nested under it, in tree order: printing
  // what reading gives makes the print canonical (only procedures that validation refuses are affected).
  auto back = parse_tree(once);
  if (back && *back != procedures) return print_once(*back);
  return once;
}

}  // namespace mend::procedure
