// The native single-file cell format (docs/cell-format.md), in YAML or JSON with the same structure.
#include "cell_formats.hpp"

#include <mend/model/number.hpp>

#include <yaml-cpp/yaml.h>

#include <cmath>

namespace mend::io::detail {
namespace {

using model::Agent;
using model::NodeId;
using model::NodeKind;
using model::Part;

constexpr int format_version = 1;

// Iterates a list-valued top-level key; reports anything else.
template <class F>
void each_item(Reading& r, const Value& doc, const char* key, const std::string& what, F&& f) {
  const Value* list = doc.find(key);
  if (!list || list->is_null()) return;
  if (!list->is_sequence()) {
    wrong_type(r, *list, std::string("'") + key + "'", "a list of " + what);
    return;
  }
  for (const Value& item : list->items) {
    if (!item.is_map()) {
      wrong_type(r, item, "an entry of '" + std::string(key) + "'", "a map");
      continue;
    }
    f(item);
  }
}

// The required `id` of a list entry.
std::optional<std::string> entry_id(Reading& r, const Value& item, const std::string& what) {
  const Value* id = item.find("id");
  if (!id) {
    r.diagnostics.error("missing-id", what + " has no 'id'", item.mark, {}, "add 'id: <name>'");
    return std::nullopt;
  }
  return text_of(r, *id, what + " id");
}

void read_agents(Reading& r, const Value& doc) {
  each_item(r, doc, "agents", "agents", [&](const Value& item) {
    auto id = entry_id(r, item, "an agent");
    if (!id) return;
    const std::string what = "agent '" + *id + "'";
    check_keys(r, item, {"id", "kind", "station", "state"}, what);
    Agent a;
    a.name = *id;
    a.mark = item.mark;
    if (const Value* k = item.find("kind")) {
      if (auto kind = enum_of<model::AgentKind>(r, *k, what + " kind", model::parse_agent_kind, "unknown-agent-kind",
                                                "human, robot or mobile"))
        a.kind = *kind;
    } else {
      r.diagnostics.error("missing-key", what + " has no 'kind'", item.mark, {},
                          "add 'kind: human|robot|mobile'");
    }
    if (const Value* s = item.find("station"); s && !s->is_null())
      if (auto t = text_of(r, *s, what + " station")) a.station = *t;
    if (const Value* s = item.find("state"))
      if (auto st = enum_of<model::AgentState>(r, *s, what + " state", model::parse_agent_state,
                                               "unknown-agent-state", "available or unavailable"))
        a.state = *st;
    r.cell.add_agent(std::move(a));
  });
}

void read_parts(Reading& r, const Value& doc) {
  each_item(r, doc, "parts", "parts", [&](const Value& item) {
    auto id = entry_id(r, item, "a part");
    if (!id) return;
    const std::string what = "part '" + *id + "'";
    check_keys(r, item, {"id", "state", "description"}, what);
    Part p;
    p.name = *id;
    p.mark = item.mark;
    if (const Value* s = item.find("state"))
      if (auto st = enum_of<model::PartState>(r, *s, what + " state", model::parse_part_state, "unknown-part-state",
                                              "ok, missing or defective"))
        p.state = *st;
    if (const Value* d = item.find("description"); d && !d->is_null())
      if (auto t = text_of(r, *d, what + " description")) p.description = *t;
    r.cell.add_part(std::move(p));
  });
}

void read_stations(Reading& r, const Value& doc) {
  each_item(r, doc, "stations", "stations", [&](const Value& item) {
    auto id = entry_id(r, item, "a station");
    if (!id) return;
    const std::string what = "station '" + *id + "'";
    check_keys(r, item, {"id", "contingency"}, what);
    model::Station s;
    s.name = *id;
    s.mark = item.mark;
    if (const Value* c = item.find("contingency")) {
      if (auto b = c->boolean()) s.contingency = *b;
      else wrong_type(r, *c, what + " contingency", "true or false");
    }
    r.cell.stations.push_back(std::move(s));
  });
  // Agents may name stations the list does not declare only when there is no list at all.
  if (r.cell.stations.empty()) return;
  for (const Agent& a : r.cell.agents) {
    if (!a.station) continue;
    bool declared = false;
    for (const auto& s : r.cell.stations) declared = declared || s.name == *a.station;
    if (!declared)
      r.diagnostics.error("unknown-station", "agent '" + a.name + "' is at station '" + *a.station +
                                                 "', which 'stations' does not declare",
                          a.mark, {}, "add the station to 'stations' or correct the agent's station");
  }
}

void read_node_extras(Reading& r, const Value& v, NodeId id) {
  model::Node& n = r.cell.node(id);
  const std::string path = r.cell.path(id);
  const Value* agents = v.find("agents");
  const Value* parts = v.find("parts");
  if (n.kind != NodeKind::atomic) {
    if (agents || parts)
      r.diagnostics.error("agents-on-composite", std::string(model::to_string(n.kind)) + " node '" + n.name +
                                                     "' has 'agents' or 'parts'; only atomic tasks do",
                          v.mark, path, "move them to the atomic tasks under it, or make it atomic");
    return;
  }
  if (agents && !agents->is_null()) {
    if (!agents->is_map()) {
      wrong_type(r, *agents, "the agents of task '" + n.name + "'", "a map agent: duration", path);
    } else {
      for (std::size_t i = 0; i < agents->keys.size(); ++i) {
        const std::string& who = agents->keys[i].name;
        const Value& dv = agents->items[i];
        auto agent = r.cell.find_agent(who);
        if (!agent) {
          r.diagnostics.error("unknown-agent", "task '" + n.name + "' names agent '" + who +
                                                   "', which 'agents' does not declare",
                              agents->keys[i].mark, path, "declare agent '" + who + "' or correct the name");
          r.explained_paths.insert(path);
          continue;
        }
        model::Capability c;
        c.agent = *agent;
        c.mark = agents->keys[i].mark;
        if (!dv.is_null()) c.duration = duration_of(r, dv, "dist", "the duration of '" + who + "' on '" + n.name + "'", path);
        if (!dv.is_null() && !c.duration) {  // already reported
          r.explained_paths.insert(path);
          continue;
        }
        r.cell.node(id).capabilities.push_back(std::move(c));
      }
    }
  }
  if (parts && !parts->is_null()) {
    if (!parts->is_sequence()) {
      wrong_type(r, *parts, "the parts of task '" + n.name + "'", "a list of part ids", path);
      return;
    }
    for (const Value& pv : parts->items) {
      auto name = text_of(r, pv, "a part of task '" + n.name + "'", path);
      if (!name) continue;
      if (auto p = r.cell.find_part(*name)) r.cell.node(id).parts.push_back(*p);
      else
        r.diagnostics.error("unknown-part", "task '" + n.name + "' names part '" + *name +
                                                "', which 'parts' does not declare",
                            pv.mark, path, "declare part '" + *name + "' or correct the name");
    }
  }
}

void read_precedences(Reading& r, const Value& doc) {
  each_item(r, doc, "precedences", "{before, after} maps", [&](const Value& item) {
    check_keys(r, item, {"before", "after"}, "a precedence");
    model::Precedence p;
    bool ok = true;
    for (auto [key, slot] : {std::pair{"before", &p.before}, std::pair{"after", &p.after}}) {
      const Value* v = item.find(key);
      if (!v) {
        r.diagnostics.error("missing-key", std::string("a precedence has no '") + key + "'",
                            item.mark, {}, "write {before: <task id>, after: <task id>}");
        ok = false;
        continue;
      }
      auto name = text_of(r, *v, std::string("a precedence's '") + key + "'");
      if (!name) {
        ok = false;
        continue;
      }
      if (auto id = r.cell.find_node(*name)) {
        *slot = *id;
      } else {
        r.diagnostics.error("unknown-node", "a precedence names task '" + *name + "', which the HTN does not have",
                            v->mark, {}, "use the id of an atomic task of the HTN");
        ok = false;
      }
    }
    if (ok) r.cell.precedences.push_back(p);
  });
}

void read_disassembly(Reading& r, const Value& doc) {
  const Value* d = doc.find("disassembly");
  if (!d || d->is_null()) return;
  if (!d->is_map()) {
    wrong_type(r, *d, "'disassembly'", "a map");
    return;
  }
  check_keys(r, *d, {"inverse_verbs", "agent", "duration_factor", "scope", "access", "transfer_duration"},
             "'disassembly'");
  model::DisassemblyRules rules;
  if (const Value* iv = d->find("inverse_verbs"); iv && !iv->is_null()) {
    if (!iv->is_map()) {
      wrong_type(r, *iv, "'disassembly.inverse_verbs'", "a map verb: inverse verb");
    } else {
      for (std::size_t i = 0; i < iv->keys.size(); ++i)
        if (auto t = text_of(r, iv->items[i], "the inverse of '" + iv->keys[i].name + "'"))
          rules.inverse_verbs.emplace_back(iv->keys[i].name, *t);
    }
  }
  if (const Value* a = d->find("agent"); a && !a->is_null()) {
    if (auto t = text_of(r, *a, "'disassembly.agent'")) {
      if (auto id = r.cell.find_agent(*t)) rules.agent = *id;
      else
        r.diagnostics.error("unknown-agent", "'disassembly.agent' names agent '" + *t +
                                                 "', which 'agents' does not declare",
                            a->mark, {}, "declare the agent or correct the name");
    }
  }
  if (const Value* f = d->find("duration_factor")) {
    if (auto x = number_of(r, *f, "'disassembly.duration_factor'")) {
      if (*x > 0 && std::isfinite(*x)) rules.duration_factor = *x;
      else
        r.diagnostics.error("non-positive-factor", "'disassembly.duration_factor' must be a positive number",
                            f->mark, {}, "use e.g. 1.0 (disassembly takes as long as assembly)");
    }
  }
  if (const Value* s = d->find("scope"); s && !s->is_null())
    if (auto t = text_of(r, *s, "'disassembly.scope'")) rules.scope = *t;
  if (const Value* t = d->find("transfer_duration"); t && !t->is_null()) {
    if (auto x = seconds_of(r, *t, "'disassembly.transfer_duration'")) {
      if (*x >= 0) rules.transfer_duration = *x;
      else
        r.diagnostics.error("non-positive-duration", "'disassembly.transfer_duration' must be a number of seconds >= 0",
                            t->mark, {}, "write the mobile platform's trip time in seconds");
    }
  }
  auto part_ref = [&](const Value& v, const std::string& what) -> std::optional<model::PartId> {
    auto name = text_of(r, v, what);
    if (!name) return std::nullopt;
    if (auto p = r.cell.find_part(*name)) return p;
    r.diagnostics.error("unknown-part", what + " names part '" + *name + "', which 'parts' does not declare",
                        v.mark, {}, "declare part '" + *name + "' or correct the name");
    return std::nullopt;
  };
  if (const Value* access = d->find("access"); access && !access->is_null()) {
    if (!access->is_sequence()) {
      wrong_type(r, *access, "'disassembly.access'", "a list of {part, covered_by} maps");
    } else {
      for (const Value& item : access->items) {
        if (!item.is_map()) {
          wrong_type(r, item, "an entry of 'disassembly.access'", "a map {part, covered_by}");
          continue;
        }
        check_keys(r, item, {"part", "covered_by"}, "an entry of 'disassembly.access'");
        const Value* part = item.find("part");
        const Value* covers = item.find("covered_by");
        if (!part || !covers) {
          r.diagnostics.error("missing-key", "an entry of 'disassembly.access' needs 'part' and 'covered_by'",
                              item.mark, {}, "write {part: <part id>, covered_by: [<part ids>]}");
          continue;
        }
        model::DisassemblyRules::Access a;
        auto p = part_ref(*part, "'disassembly.access' part");
        if (!covers->is_sequence()) {
          wrong_type(r, *covers, "'covered_by'", "a list of part ids");
          continue;
        }
        bool ok = p.has_value();
        for (const Value& c : covers->items) {
          if (auto q = part_ref(c, "'covered_by'")) a.covered_by.push_back(*q);
          else ok = false;
        }
        if (!ok) continue;
        a.part = *p;
        rules.access.push_back(std::move(a));
      }
    }
  }
  r.cell.disassembly = std::move(rules);
}

// ---- writing ----

Json duration_json(const model::Duration& d) {
  using K = model::Duration::Kind;
  switch (d.kind) {
    case K::deterministic: return d.a;
    case K::uniform: return Json{{"dist", "uniform"}, {"low", d.a}, {"high", d.b}};
    case K::normal:
    case K::lognormal: return Json{{"dist", std::string(model::to_string(d.kind))}, {"mean", d.a}, {"stddev", d.b}};
  }
  return d.a;
}

Json node_json(const model::Cell& cell, NodeId id) {
  const model::Node& n = cell.node(id);
  Json j;
  j["id"] = n.name;
  j["type"] = std::string(model::to_string(n.kind));
  if (n.kind == NodeKind::atomic) {
    Json agents = Json::object();
    for (const auto& c : n.capabilities) agents[cell.agent(c.agent).name] = c.duration ? duration_json(*c.duration) : Json();
    j["agents"] = agents;
    if (!n.parts.empty()) {
      Json parts = Json::array();
      for (auto p : n.parts) parts.push_back(cell.part(p).name);
      j["parts"] = parts;
    }
  }
  if (!n.children.empty() || n.kind != NodeKind::atomic) {
    Json children = Json::array();
    for (NodeId c : n.children) children.push_back(node_json(cell, c));
    j["children"] = children;
  }
  return j;
}

// YAML would read these unquoted texts as something other than the same string.
bool needs_quotes(const std::string& s) {
  if (s.empty()) return true;
  static const std::set<std::string> special{"~", "null", "Null", "NULL", "true", "True", "TRUE", "false",
                                             "False", "FALSE", "yes", "Yes", "YES", "no", "No", "NO",
                                             "on", "On", "ON", "off", "Off", "OFF", "y", "n", "Y", "N"};
  if (special.count(s)) return true;
  Value probe;
  probe.kind = Value::Kind::scalar;
  probe.text = s;
  return probe.number().has_value() || s.front() == ' ' || s.back() == ' ';
}

bool all_scalars(const Json& j) {
  for (const auto& item : j) if (item.is_structured()) return false;
  return true;
}

void emit(YAML::Emitter& out, const Json& j) {
  if (j.is_object()) {
    out << (all_scalars(j) && !j.empty() ? YAML::Flow : YAML::Block) << YAML::BeginMap;
    for (const auto& [k, v] : j.items()) {
      out << YAML::Key;
      if (needs_quotes(k)) out << YAML::DoubleQuoted;
      out << k << YAML::Value;
      emit(out, v);
    }
    out << YAML::EndMap;
  } else if (j.is_array()) {
    out << (all_scalars(j) ? YAML::Flow : YAML::Block) << YAML::BeginSeq;
    for (const auto& v : j) emit(out, v);
    out << YAML::EndSeq;
  } else if (j.is_string()) {
    const auto& s = j.get_ref<const std::string&>();
    if (needs_quotes(s)) out << YAML::DoubleQuoted;
    out << s;
  } else if (j.is_number_float()) {
    out << model::exact_number(j.get<double>());
  } else if (j.is_null()) {
    out << YAML::Null;
  } else {
    out << j.dump();
  }
}

}  // namespace

void read_rule_sections(Reading& r, const Value& doc) {
  read_parts(r, doc);
  read_stations(r, doc);
  read_disassembly(r, doc);
}

Reading read_native(const Value& doc) {
  Reading r;
  check_keys(r, doc, {"mend", "name", "agents", "parts", "stations", "htn", "precedences", "disassembly"},
             "the cell");
  if (const Value* v = doc.find("mend")) {
    auto version = v->number();
    if (!version || *version != format_version)
      r.diagnostics.error("unsupported-version", "format version 'mend: " + v->text + "' is not supported",
                          v->mark, {}, "this mend reads 'mend: 1'");
  }
  if (const Value* v = doc.find("name"))
    if (auto t = text_of(r, *v, "'name'")) r.cell.name = *t;
  read_agents(r, doc);
  read_parts(r, doc);
  read_stations(r, doc);
  if (const Value* htn = doc.find("htn"); htn && !htn->is_null()) {
    build_htn(r, *htn, {"agents", "parts"}, [&](const Value& v, NodeId id) { read_node_extras(r, v, id); });
  } else {
    r.diagnostics.error("missing-key", "the cell has no 'htn'", doc.mark, {},
                        "add 'htn:' with the root node {id, type, children}");
  }
  read_precedences(r, doc);
  read_disassembly(r, doc);
  return r;
}

Json native_json(const model::Cell& cell) {
  Json j;
  j["mend"] = format_version;
  j["name"] = cell.name;
  Json agents = Json::array();
  for (const auto& a : cell.agents) {
    Json e{{"id", a.name}, {"kind", std::string(model::to_string(a.kind))}};
    if (a.station) e["station"] = *a.station;
    if (a.state != model::AgentState::available) e["state"] = std::string(model::to_string(a.state));
    agents.push_back(e);
  }
  j["agents"] = agents;
  if (!cell.parts.empty()) {
    Json parts = Json::array();
    for (const auto& p : cell.parts) {
      Json e{{"id", p.name}, {"state", std::string(model::to_string(p.state))}};
      if (!p.description.empty()) e["description"] = p.description;
      parts.push_back(e);
    }
    j["parts"] = parts;
  }
  if (!cell.stations.empty()) {
    Json stations = Json::array();
    for (const auto& s : cell.stations) stations.push_back(Json{{"id", s.name}, {"contingency", s.contingency}});
    j["stations"] = stations;
  }
  if (cell.root.valid()) j["htn"] = node_json(cell, cell.root);
  if (!cell.precedences.empty()) {
    Json list = Json::array();
    for (const auto& p : cell.precedences)
      list.push_back(Json{{"before", cell.node(p.before).name}, {"after", cell.node(p.after).name}});
    j["precedences"] = list;
  }
  if (cell.disassembly) {
    const auto& d = *cell.disassembly;
    Json e = Json::object();
    Json verbs = Json::object();
    for (const auto& [verb, inverse] : d.inverse_verbs) verbs[verb] = inverse;
    e["inverse_verbs"] = verbs;
    if (d.agent) e["agent"] = cell.agent(*d.agent).name;
    e["duration_factor"] = d.duration_factor;
    if (d.scope) e["scope"] = *d.scope;
    if (!d.access.empty()) {
      Json access = Json::array();
      for (const auto& a : d.access) {
        Json covers = Json::array();
        for (auto c : a.covered_by) covers.push_back(cell.part(c).name);
        access.push_back(Json{{"part", cell.part(a.part).name}, {"covered_by", covers}});
      }
      e["access"] = access;
    }
    if (d.transfer_duration) e["transfer_duration"] = *d.transfer_duration;
    j["disassembly"] = e;
  }
  return j;
}

std::expected<void, model::Error> check_nesting(const Json& document, const model::Cell& cell) {
  // The deepest chain of maps and lists, walked without recursion.
  const std::size_t limit = DocumentLimits{}.max_depth;
  std::size_t deepest = 0;
  std::vector<std::pair<const Json*, std::size_t>> open{{&document, 1}};
  while (!open.empty()) {
    const auto [j, depth] = open.back();
    open.pop_back();
    if (!j->is_structured()) continue;
    deepest = std::max(deepest, depth);
    for (const auto& item : *j) open.emplace_back(&item, depth + 1);
  }
  if (deepest <= limit) return {};
  // The HTN makes the depth: name its deepest node.
  std::vector<std::size_t> level(cell.nodes.size(), 0);
  model::NodeId bottom = cell.root;
  for (model::NodeId id : cell.preorder())
    for (model::NodeId child : cell.node(id).children) {
      level[child.index()] = level[id.index()] + 1;
      if (level[child.index()] > level[bottom.index()]) bottom = child;
    }
  const std::string levels = std::to_string(level[bottom.index()] + 1);
  model::Error e{"the HTN is " + levels + " levels deep (down to '" + model::excerpt(cell.node(bottom).name) +
                     "'): written, the file would nest " + std::to_string(deepest) +
                     " maps and lists, more than the " + std::to_string(limit) + " mend reads back",
                 {}, model::ErrorKind::unwritable};
  e.details.error("too-deep-to-write", e.message, cell.node(bottom).mark, cell.path(bottom),
                  "flatten the HTN (merge nested sequential or parallel nodes): mend reads about " +
                      std::to_string((limit - 2) / 2) + " HTN levels back");
  return std::unexpected(std::move(e));
}

std::string emit_yaml(const Json& data) {
  YAML::Emitter out;
  out.SetIndent(2);
  emit(out, data);
  return std::string(out.c_str()) + "\n";
}

}  // namespace mend::io::detail

namespace mend::io {

std::expected<std::string, model::Error> write_native(const model::Cell& cell, Syntax syntax) {
  const detail::Json data = detail::native_json(cell);
  if (auto nested = detail::check_nesting(data, cell); !nested) return std::unexpected(std::move(nested.error()));
  if (syntax == Syntax::json) return data.dump(2) + "\n";
  return detail::emit_yaml(data);
}

}  // namespace mend::io
