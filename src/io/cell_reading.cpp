// Reading helpers shared by the native and the authors' cell formats.
#include "cell_formats.hpp"

#include <mend/model/number.hpp>

#include <unordered_map>
#include <utility>

namespace mend::io::detail {

using model::NodeId;
using model::NodeKind;

void wrong_type(Reading& r, const Value& v, const std::string& what, const std::string& expected,
                const std::string& node_path) {
  r.unreadable = true;
  std::string got(v.kind_name());
  if (v.is_scalar()) got += " '" + model::excerpt(v.text) + "'";
  r.diagnostics.error("wrong-type", what + " must be " + expected + ", not " + got, v.mark,
                      node_path, "write " + what + " as " + expected);
}

void check_keys(Reading& r, const Value& map, const std::vector<std::string_view>& allowed,
                const std::string& what, const std::string& node_path) {
  for (std::size_t i = 0; i < map.keys.size(); ++i) {
    const std::string& key = map.keys[i].name;
    const auto& mark = map.keys[i].mark;
    bool known = false;
    for (auto a : allowed) known = known || a == key;
    if (!known) {
      std::string list;
      for (auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      r.diagnostics.warning("unknown-key", what + " has an unknown key '" + key + "' (ignored)",
                            mark, node_path, "the keys here are: " + list);
    }
  }
}

std::optional<std::string> text_of(Reading& r, const Value& v, const std::string& what,
                                   const std::string& node_path) {
  if (v.is_scalar()) return v.text;
  wrong_type(r, v, what, "a single value (text)", node_path);
  return std::nullopt;
}

std::optional<double> number_of(Reading& r, const Value& v, const std::string& what,
                                const std::string& node_path) {
  if (auto d = v.number()) return d;
  wrong_type(r, v, what, "a number", node_path);
  return std::nullopt;
}

std::optional<double> seconds_of(Reading& r, const Value& v, const std::string& what,
                                 const std::string& node_path) {
  auto s = number_of(r, v, what, node_path);
  if (!s) return std::nullopt;
  if (auto problem = model::time_range_problem(*s)) {
    r.unreadable = true;
    r.diagnostics.error("time-out-of-range", what + " is " + v.text + " s: " + *problem, v.mark,
                        node_path, model::time_range_hint());
    return std::nullopt;
  }
  return s;
}

std::optional<model::Duration> duration_of(Reading& r, const Value& v, std::string_view kind_key,
                                           const std::string& what, const std::string& node_path) {
  using K = model::Duration::Kind;
  if (v.is_scalar()) {
    auto s = seconds_of(r, v, what, node_path);
    if (!s) return std::nullopt;
    return model::Duration::fixed(*s);
  }
  if (!v.is_map()) {
    wrong_type(r, v, what, "a number of seconds or a distribution map", node_path);
    return std::nullopt;
  }
  const std::string key(kind_key);
  const Value* kind_value = v.find(key);
  if (!kind_value) {
    r.diagnostics.error("missing-key", what + " has no '" + key + "' (the distribution)", v.mark,
                        node_path, "add '" + key + ": det' (or uniform, normal, lognormal)");
    return std::nullopt;
  }
  auto kind_text = text_of(r, *kind_value, what + " '" + key + "'", node_path);
  if (!kind_text) return std::nullopt;
  std::optional<K> kind = *kind_text == "det" ? std::optional<K>(K::deterministic)
                                              : model::parse_duration_kind(*kind_text);
  if (!kind) {
    r.diagnostics.error("unknown-distribution", what + ": unknown distribution '" + *kind_text + "'",
                        kind_value->mark, node_path, "use det, deterministic, uniform, normal or lognormal");
    return std::nullopt;
  }
  auto field = [&](const char* name) -> std::optional<double> {
    const Value* f = v.find(name);
    if (!f) {
      r.diagnostics.error("missing-key",
                          what + ": a " + *kind_text + " duration needs '" + name + "'", v.mark,
                          node_path, std::string("add '") + name + ": <seconds>'");
      return std::nullopt;
    }
    return seconds_of(r, *f, what + " '" + name + "'", node_path);
  };
  model::Duration d;
  d.kind = *kind;
  std::optional<double> a, b;
  switch (*kind) {
    case K::deterministic:
      check_keys(r, v, {key, "mean"}, what, node_path);
      a = field("mean");
      b = 0.0;
      break;
    case K::uniform:
      check_keys(r, v, {key, "low", "high"}, what, node_path);
      a = field("low");
      b = field("high");
      break;
    case K::normal:
    case K::lognormal:
      check_keys(r, v, {key, "mean", "stddev"}, what, node_path);
      a = field("mean");
      b = field("stddev");
      break;
  }
  if (!a || !b) return std::nullopt;
  d.a = *a;
  d.b = *b;
  return d;
}

void build_htn(Reading& r, const Value& root, std::initializer_list<std::string_view> extra_keys,
               const std::function<void(const Value&, NodeId)>& on_node) {
  model::Cell& cell = r.cell;
  std::vector<std::string_view> keys{"id", "type", "children"};
  keys.insert(keys.end(), extra_keys.begin(), extra_keys.end());
  // The nodes are counted first so that the cell's node table is allocated once: grown by doubling, a
  // 200 000-node table would need one and a half times its size while it is copied.
  std::size_t maps = 0;
  for (std::vector<const Value*> open{&root}; !open.empty();) {
    const Value* v = open.back();
    open.pop_back();
    if (!v->is_map()) continue;
    ++maps;
    if (const Value* children = v->find("children"); children && children->is_sequence())
      for (const Value& c : children->items) open.push_back(&c);
  }
  cell.nodes.reserve(cell.nodes.size() + maps);

  // Creates the node for one map (id and type read, problems reported); children are handled later.
  auto create = [&](const Value& v, NodeId parent, const std::string& parent_path) -> std::optional<NodeId> {
    const std::string where_name = parent_path.empty() ? "the HTN root" : "a child of " + parent_path;
    if (!v.is_map()) {
      wrong_type(r, v, "an HTN node (" + where_name + ")", "a map with id and type", parent_path);
      return std::nullopt;
    }
    std::string name;
    bool id_reported = true;  // a missing or unreadable id is reported here; an empty one by the validator
    if (const Value* id = v.find("id")) {
      if (auto t = text_of(r, *id, "a node's id", parent_path)) name = *t, id_reported = false;
    } else {
      r.diagnostics.error("missing-id", "an HTN node (" + where_name + ") has no 'id'", v.mark,
                          parent_path, "add 'id: <unique name>'");
    }
    const std::string path = parent_path.empty() ? name : parent_path + "/" + name;
    if (id_reported) r.explained_paths.insert(path);
    NodeKind kind = NodeKind::atomic;
    if (const Value* type = v.find("type")) {
      if (auto k = enum_of<NodeKind>(r, *type, "the type of node '" + name + "'", model::parse_node_kind,
                                     "unknown-kind", "sequential, parallel, independent or atomic", path))
        kind = *k;
      else
        r.explained_paths.insert(path);
    } else {
      r.explained_paths.insert(path);
      r.diagnostics.error("missing-type", "node '" + name + "' has no 'type'", v.mark, path,
                          "add 'type: sequential|parallel|independent|atomic'");
    }
    NodeId id = cell.add_node(name, kind, parent);
    cell.node(id).mark = v.mark;
    check_keys(r, v, keys, "node '" + name + "'", path);
    return id;
  };

  // Explicit stack: HTNs from files may be deep, and recursion would be bounded only by the document limit.
  std::vector<std::pair<const Value*, NodeId>> stack;
  if (auto id = create(root, NodeId{}, {})) stack.emplace_back(&root, *id);
  while (!stack.empty()) {
    auto [v, id] = stack.back();
    stack.pop_back();
    const std::string path = cell.path(id);
    if (const Value* children = v->find("children"); children && !children->is_null()) {
      if (!children->is_sequence()) {
        wrong_type(r, *children, "the children of '" + cell.node(id).name + "'", "a list of nodes", path);
      } else {
        std::vector<std::pair<const Value*, NodeId>> created;
        for (const Value& c : children->items)
          if (auto cid = create(c, id, path)) created.emplace_back(&c, *cid);
        for (auto it = created.rbegin(); it != created.rend(); ++it) stack.push_back(*it);
      }
    }
    on_node(*v, id);
  }
}

}  // namespace mend::io::detail
