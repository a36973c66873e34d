// The paper authors' three-file cell format: an HTN, a task model and a problem description
// (see ../shared/lockheed/README.md and docs/cell-format.md, "The authors' format").
#include "cell_formats.hpp"

#include <mend/io/output.hpp>
#include <mend/model/validate.hpp>

#include <algorithm>
#include <map>
#include <unordered_map>

namespace mend::io::detail {
namespace {

using model::AgentKind;
using model::NodeId;
using model::NodeKind;

// "p12_" at the start of an HTN id: the authors' multi-product prefix. Ids starting with "recovery" carry none.
std::string task_model_key(const std::string& id) {
  if (id.starts_with("recovery")) return id;
  std::size_t i = 1;
  if (id.size() < 3 || id[0] != 'p') return id;
  while (i < id.size() && std::isdigit(static_cast<unsigned char>(id[i]))) ++i;
  if (i == 1 || i >= id.size() || id[i] != '_') return id;
  return id.substr(i + 1);
}

// "A_r1" -> ("A", "r1"); ids without a one-letter station prefix are returned whole.
std::pair<std::optional<std::string>, std::string_view> split_station(std::string_view id) {
  if (id.size() > 2 && std::isupper(static_cast<unsigned char>(id[0])) && id[1] == '_')
    return {std::string(id.substr(0, 1)), id.substr(2)};
  return {std::nullopt, id};
}

bool all_digits(std::string_view s) {
  return std::all_of(s.begin(), s.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
}

void read_problem_agents(Reading& r, const Value& pd) {
  const Value* agents = pd.find("agents");
  if (!agents || agents->is_null()) {
    r.diagnostics.error("missing-key", "the problem description has no 'agents'", pd.mark, {},
                        "add 'agents: {id: available, ...}'");
    return;
  }
  auto add = [&](const std::string& name, model::AgentState state, const model::SourceMark& mark) {
    if (r.cell.find_agent(name)) {
      r.diagnostics.error("duplicate-agent", "agent id '" + name + "' is listed twice", mark, {},
                          "list every agent once");
      return;
    }
    model::Agent a;
    a.name = name;
    a.kind = authors_agent_kind(name);
    a.station = authors_station(name);
    a.state = state;
    a.mark = mark;
    r.cell.add_agent(std::move(a));
  };
  if (agents->is_sequence()) {
    for (const Value& item : agents->items)
      if (auto t = text_of(r, item, "an agent id")) add(*t, model::AgentState::available, item.mark);
  } else if (agents->is_map()) {
    for (std::size_t i = 0; i < agents->keys.size(); ++i) {
      const Value& sv = agents->items[i];
      auto state = enum_of<model::AgentState>(r, sv, "the state of agent '" + agents->keys[i].name + "'",
                                              model::parse_agent_state, "unknown-agent-state",
                                              "available or unavailable");
      if (state) add(agents->keys[i].name, *state, agents->keys[i].mark);
    }
  } else {
    wrong_type(r, *agents, "'agents'", "a map id: available|unavailable or a list of ids");
  }
}

void derive_stations(model::Cell& cell) {
  for (const auto& a : cell.agents) {
    if (!a.station) continue;
    bool known = std::any_of(cell.stations.begin(), cell.stations.end(),
                             [&](const model::Station& s) { return s.name == *a.station; });
    if (!known) cell.stations.push_back({*a.station, false, a.mark});
  }
}

// The agent ids a value lists: a list of ids (or one id, as the authors sometimes wrote).
std::vector<std::pair<std::string, model::SourceMark>> id_list(Reading& r, const Value& v, const std::string& what,
                                                                const std::string& path) {
  std::vector<std::pair<std::string, model::SourceMark>> out;
  if (v.is_null()) return out;
  if (v.is_scalar()) {
    out.emplace_back(v.text, v.mark);
    return out;
  }
  if (!v.is_sequence()) {
    wrong_type(r, v, what, "a list of agent ids", path);
    return out;
  }
  for (const Value& item : v.items)
    if (auto t = text_of(r, item, "an id in " + what, path)) out.emplace_back(*t, item.mark);
  return out;
}

struct TaskModelEntry {
  const Value* value = nullptr;
  model::SourceMark mark;
  bool used = false;
};

void apply_task_model(Reading& r, NodeId id, const Value* htn_node, std::unordered_map<std::string, TaskModelEntry>& tm,
                      const std::string& tm_file, bool compat) {
  model::Cell& cell = r.cell;
  const std::string name = cell.node(id).name;
  const std::string path = cell.path(id);
  std::vector<std::pair<std::string, model::SourceMark>> htn_agents;
  if (const Value* a = htn_node->find("agent")) htn_agents = id_list(r, *a, "the 'agent' of '" + name + "'", path);

  auto it = tm.find(name);
  if (it == tm.end()) it = tm.find(task_model_key(name));
  if (it == tm.end()) {
    const std::string key = task_model_key(name);
    if (!compat) {
      r.diagnostics.error("no-task-model-entry",
                          "task '" + name + "' has no entry '" + key + "' in the task model " + tm_file,
                          cell.node(id).mark, path, "add '" + key + ": {agent_model: [...], duration_model: {...}}'");
      r.explained_paths.insert(path);
      return;
    }
    r.diagnostics.warning("compat-htn-agents", "task '" + name + "' has no task-model entry '" + key +
                                                   "'; its HTN 'agent' list is used with 0 s durations",
                          cell.node(id).mark, path, "add the entry to the task model");
    for (const auto& [who, mark] : htn_agents) {
      if (auto agent = cell.find_agent(who)) cell.node(id).capabilities.push_back({*agent, model::Duration::fixed(0), mark});
      else
        r.diagnostics.error("unknown-agent", "task '" + name + "' names agent '" + who +
                                                 "', which the problem description does not list",
                            mark, path, "add '" + who + "' to the problem description's agents");
    }
    return;
  }
  TaskModelEntry& entry = it->second;
  entry.used = true;
  const Value& e = *entry.value;
  const std::string what = "the task model entry '" + it->first + "'";
  if (!e.is_map()) {
    wrong_type(r, e, what, "a map {agent_model, duration_model}", path);
    return;
  }
  check_keys(r, e, {"agent_model", "duration_model"}, what, path);
  std::vector<std::pair<std::string, model::SourceMark>> capable;
  if (const Value* am = e.find("agent_model")) capable = id_list(r, *am, what + " 'agent_model'", path);
  else
    r.diagnostics.error("missing-key", what + " has no 'agent_model'", e.mark, path,
                        "add 'agent_model: [agent ids]'");
  const Value* dm = e.find("duration_model");
  if (dm && !dm->is_null() && !dm->is_map()) {
    wrong_type(r, *dm, what + " 'duration_model'", "a map agent: {id: det, mean: seconds}", path);
    dm = nullptr;
  }
  for (const auto& [who, mark] : capable) {
    auto agent = cell.find_agent(who);
    if (!agent) {
      r.diagnostics.error("unknown-agent", "task '" + name + "': agent_model names agent '" + who +
                                               "', which the problem description does not list",
                          mark, path, "add '" + who + "' to the problem description's agents or correct the id");
      r.explained_paths.insert(path);
      continue;
    }
    model::Capability c{*agent, std::nullopt, mark};
    if (const Value* dv = dm ? dm->find(who) : nullptr) {
      c.duration = duration_of(r, *dv, "id", "the duration of '" + who + "' on '" + name + "'", path);
      if (!c.duration) {  // reported
        r.explained_paths.insert(path);
        continue;
      }
    } else if (compat) {
      c.duration = model::Duration::fixed(0);
      r.diagnostics.warning("compat-zero-duration", "task '" + name + "': agent '" + who +
                                                        "' has no duration in the task model; read as 0 s",
                            mark, path, "add '" + who + ": {id: det, mean: <seconds>}' to its duration_model");
    }
    cell.node(id).capabilities.push_back(std::move(c));
  }
  if (dm) {
    for (std::size_t i = 0; i < dm->keys.size(); ++i) {
      const std::string& who = dm->keys[i].name;
      bool listed = std::any_of(capable.begin(), capable.end(), [&](const auto& p) { return p.first == who; });
      if (listed) continue;
      const std::string message = "task '" + name + "': duration_model has an entry for agent '" + who +
                                  "', which its agent_model does not list";
      if (compat)
        r.diagnostics.warning("duration-without-agent", message + " (ignored)", dm->keys[i].mark, path,
                              "key the duration by an agent of agent_model, or add '" + who + "' to agent_model");
      else
        r.diagnostics.error("duration-without-agent", message, dm->keys[i].mark, path,
                            "key the duration by an agent of agent_model, or add '" + who + "' to agent_model");
    }
  }
  // The task model is the authority; the HTN's list is informative only.
  std::set<std::string> a, b;
  for (const auto& p : capable) a.insert(p.first);
  for (const auto& p : htn_agents) b.insert(p.first);
  if (htn_node->has("agent") && a != b) {
    auto join = [](const std::set<std::string>& s) {
      std::string out;
      for (const auto& x : s) out += (out.empty() ? "" : ", ") + x;
      return "[" + out + "]";
    };
    r.diagnostics.warning("htn-agent-mismatch", "task '" + name + "': the HTN lists agents " + join(b) +
                                                    " but the task model " + join(a) + "; the task model is used",
                          cell.node(id).mark, path, "make the HTN's 'agent' list match the task model");
  }
}

std::string stem_of(const std::filesystem::path& problem, const std::filesystem::path& htn) {
  std::string s = (problem.empty() ? htn : problem).stem().string();
  // Ours are <stem>_problem_description.yaml, the authors' problem_description_<stem>.yaml.
  for (const std::string suffix : {"_problem_description", "_htn"})
    if (s.size() > suffix.size() && s.ends_with(suffix)) return s.substr(0, s.size() - suffix.size());
  if (const std::string prefix = "problem_description_"; s.size() > prefix.size() && s.starts_with(prefix))
    return s.substr(prefix.size());
  return s;
}

}  // namespace

AgentKind authors_agent_kind(std::string_view id) {
  auto [station, rest] = split_station(id);
  if (rest == "H" || (rest.size() > 1 && rest[0] == 'H' && all_digits(rest.substr(1)))) return AgentKind::human;
  if (rest.size() >= 2 && rest.ends_with("_H")) return AgentKind::human;  // contingency_H
  if (rest.size() > 1 && rest[0] == 'm' && all_digits(rest.substr(1))) return AgentKind::mobile;
  return AgentKind::robot;
}

std::optional<std::string> authors_station(std::string_view id) { return split_station(id).first; }

std::expected<Reading, model::Error> read_authors(const std::filesystem::path& htn_path,
                                                  const std::filesystem::path& tm_path,
                                                  const std::filesystem::path& pd_path, const LoadOptions& options) {
  const bool compat = options.compat == Compat::authors;
  Reading r;
  // Read all three first so that every unreadable file is reported at once.
  model::Error failure;
  failure.kind = model::ErrorKind::unreadable;
  auto load = [&](const std::filesystem::path& p, const char* role) -> std::optional<Value> {
    auto doc = read_document(p);
    if (doc) return std::move(*doc);
    failure.message += (failure.message.empty() ? "" : "; ") + std::string(role) + ": " + doc.error().message;
    failure.details.append(doc.error().details);
    return std::nullopt;
  };
  std::optional<Value> pd;
  if (!pd_path.empty()) pd = load(pd_path, "problem description");
  auto htn = load(htn_path, "HTN");
  auto tm = load(tm_path, "task model");
  if (!failure.message.empty()) return std::unexpected(failure);
  r.files = {htn_path, tm_path};
  if (!pd_path.empty()) r.files.push_back(pd_path);

  if (pd) {
    if (!pd->is_map()) {
      wrong_type(r, *pd, "the problem description", "a map with agents, htn_model_id and task_model_id");
    } else {
      check_keys(r, *pd, {"agents", "htn_model_id", "task_model_id", "num_tasks", "num_agents"},
                 "the problem description");
      read_problem_agents(r, *pd);
    }
  }

  // Task model: key -> entry, checked before the HTN so tasks can be matched to it.
  std::unordered_map<std::string, TaskModelEntry> entries;
  std::vector<std::string> order;
  if (!tm->is_map()) {
    wrong_type(r, *tm, "the task model " + tm_path.string(), "a map task id: {agent_model, duration_model}");
  } else {
    for (std::size_t i = 0; i < tm->keys.size(); ++i) {  // keys are unique: the parser refuses repeats
      entries[tm->keys[i].name] = {&tm->items[i], tm->keys[i].mark, false};
      order.push_back(tm->keys[i].name);
    }
  }
  if (!pd) {
    // Without a problem description the agents are the task model's, all available.
    for (const auto& key : order) {
      const Value* am = entries[key].value->find("agent_model");
      if (!am) continue;
      Reading scratch;  // type problems are reported when the entry is applied
      for (const auto& [who, mark] : id_list(scratch, *am, "", {}))
        if (!r.cell.find_agent(who))
          r.cell.add_agent({who, authors_agent_kind(who), authors_station(who), model::AgentState::available, mark});
    }
    r.diagnostics.warning("no-problem-description",
                          "no problem description: the agents are those the task model names, all available", {}, {},
                          "pass the problem description to read the agents and their states");
  }
  derive_stations(r.cell);

  if (htn->is_null()) {
    r.diagnostics.error("missing-key", "the HTN file " + htn_path.string() + " is empty", htn->mark, {},
                        "write the HTN root {id, type, children}");
  } else {
    std::vector<std::pair<const Value*, NodeId>> atomic;
    build_htn(r, *htn, {"agent"}, [&](const Value& v, NodeId id) {
      if (r.cell.node(id).kind == NodeKind::atomic) atomic.emplace_back(&v, id);
      else if (v.has("agent"))
        r.diagnostics.warning("agents-on-composite", "composite node '" + r.cell.node(id).name +
                                                         "' has an 'agent' list (ignored)",
                              v.mark, r.cell.path(id), "remove it; only atomic tasks have agents");
    });
    // build_htn visits in preorder, so messages come in file order.
    for (const auto& [v, id] : atomic) apply_task_model(r, id, v, entries, tm_path.string(), compat);
  }
  for (const auto& key : order)
    if (!entries[key].used)
      r.diagnostics.warning("unused-task-model-entry", "the task model has an entry '" + key +
                                                           "' that no task of the HTN uses",
                            entries[key].mark, {}, "remove it or add the task to the HTN");

  if (pd && pd->is_map()) {
    auto declared = [&](const char* key, std::size_t actual, const std::string& what) {
      const Value* v = pd->find(key);
      if (!v) return;
      auto n = number_of(r, *v, std::string("'") + key + "'");
      if (n && *n != static_cast<double>(actual))
        r.diagnostics.warning("count-mismatch", std::string("'") + key + ": " + v->text + "' but there are " +
                                                    std::to_string(actual) + " " + what,
                              v->mark, {}, "set " + std::string(key) + " to " + std::to_string(actual) +
                                               " (mend counts the lists; the number is not used)");
    };
    declared("num_tasks", r.cell.root.valid() ? r.cell.atomic_tasks().size() : 0, "atomic tasks in the HTN");
    declared("num_agents", r.cell.agents.size(), "agents listed");
  }
  r.cell.name = stem_of(pd_path, htn_path);
  return r;
}

}  // namespace mend::io::detail

namespace mend::io {
namespace {

using detail::Json;

Json authors_node(const model::Cell& cell, model::NodeId id) {
  const model::Node& n = cell.node(id);
  Json j;
  j["id"] = n.name;
  j["type"] = std::string(model::to_string(n.kind));
  if (n.kind == model::NodeKind::atomic) {
    Json agents = Json::array();
    for (const auto& c : n.capabilities) agents.push_back(cell.agent(c.agent).name);
    j["agent"] = agents;
  } else {
    Json children = Json::array();
    for (model::NodeId c : n.children) children.push_back(authors_node(cell, c));
    j["children"] = children;
  }
  return j;
}

// One warning per kind of loss, with how many and a few examples.
struct Losses {
  std::map<std::string, std::vector<std::string>> items;
  void add(const std::string& what, std::string example) { items[what].push_back(std::move(example)); }
  void report(model::Diagnostics& out) const {
    for (const auto& [what, examples] : items) {
      std::string list;
      for (std::size_t i = 0; i < examples.size() && i < 5; ++i) list += (i ? ", " : "") + examples[i];
      if (examples.size() > 5) list += ", ...";
      out.warning("lost-in-authors-format", what + " (" + std::to_string(examples.size()) + "): " + list, {}, {},
                  "keep the native file as the reference; the authors' format cannot hold this");
    }
  }
};

}  // namespace

std::expected<model::Diagnostics, model::Error> write_authors(const model::Cell& cell,
                                                              const std::filesystem::path& dir,
                                                              const std::string& stem,
                                                              const std::vector<std::filesystem::path>& inputs) {
  model::Error failure;
  if (const std::string why = unsafe_stem(stem); !why.empty()) {
    failure.kind = model::ErrorKind::unwritable;
    failure.message = "the file stem '" + model::excerpt(stem) + "' cannot name files inside '" + dir.string() +
                      "': " + why + "; choose a stem of letters, digits, '-', '_' and '.'";
    return std::unexpected(failure);
  }
  failure.details = model::validate(cell, {.allow_zero_durations = true});
  for (const auto& a : cell.agents)
    if (a.name.empty() || a.name.find_first_of(" \t\n") != std::string::npos)
      failure.details.error("unwritable-id", "agent id '" + a.name + "' cannot be a key of the authors' files", a.mark,
                            {}, "rename the agent");
  if (failure.details.has_errors()) {
    failure.message = "the cell cannot be written in the authors' format: " +
                      std::to_string(failure.details.error_count()) + " problems";
    return std::unexpected(failure);
  }

  Losses losses;
  Json task_model = Json::object();
  for (model::NodeId id : cell.atomic_tasks()) {
    const model::Node& n = cell.node(id);
    Json agent_model = Json::array();
    Json duration_model = Json::object();
    for (const auto& c : n.capabilities) {
      const std::string& who = cell.agent(c.agent).name;
      agent_model.push_back(who);
      const double mean = c.duration ? c.duration->mean() : 0.0;
      if (c.duration && c.duration->kind != model::Duration::Kind::deterministic)
        losses.add("non-deterministic durations written as their mean", n.name + "/" + who);
      duration_model[who] = Json{{"id", "det"}, {"mean", mean}};
    }
    task_model[n.name] = Json{{"agent_model", agent_model}, {"duration_model", duration_model}};
    if (!n.parts.empty()) losses.add("task parts", n.name);
  }
  Json agents = Json::object();
  for (const auto& a : cell.agents) {
    agents[a.name] = std::string(model::to_string(a.state));
    if (detail::authors_agent_kind(a.name) != a.kind)
      losses.add("agent kinds the ids do not imply", a.name + " (" + std::string(model::to_string(a.kind)) + ")");
    if (detail::authors_station(a.name) != a.station)
      losses.add("agent stations the ids do not imply", a.name + " (" + a.station.value_or("none") + ")");
  }
  for (const auto& p : cell.parts) losses.add("parts", p.name);
  for (const auto& s : cell.stations) {
    bool implied = std::any_of(cell.agents.begin(), cell.agents.end(),
                               [&](const model::Agent& a) { return detail::authors_station(a.name) == s.name; });
    if (!implied || s.contingency) losses.add("stations (only those the agent ids imply are kept, none as contingency)", s.name);
  }
  for (const auto& p : cell.precedences)
    losses.add("extra precedences", cell.node(p.before).name + " -> " + cell.node(p.after).name);
  if (cell.disassembly) losses.add("disassembly rules", "disassembly");
  if (!cell.name.empty() && cell.name != stem) losses.add("the cell name (the file stem is used)", cell.name);

  const std::string htn_file = stem + "_htn.yaml";
  const std::string tm_file = stem + "_task_model.yaml";
  const std::string pd_file = stem + "_problem_description.yaml";
  Json problem = Json::object();
  problem["num_tasks"] = cell.atomic_tasks().size();
  problem["num_agents"] = cell.agents.size();
  problem["agents"] = agents;
  problem["task_model_id"] = tm_file;
  problem["htn_model_id"] = htn_file;

  const Json htn = authors_node(cell, cell.root);
  if (auto nested = detail::check_nesting(htn, cell); !nested) return std::unexpected(std::move(nested.error()));
  std::vector<OutputFile> files{{dir / htn_file, detail::emit_yaml(htn)},
                                {dir / tm_file, detail::emit_yaml(task_model)},
                                {dir / pd_file, detail::emit_yaml(problem)}};
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    failure.kind = model::ErrorKind::unreadable;
    failure.message = "cannot create the directory '" + dir.string() + "': " + ec.message();
    return std::unexpected(failure);
  }
  auto written = write_outputs(files, inputs);
  if (!written) return std::unexpected(written.error());
  model::Diagnostics warnings;
  losses.report(warnings);
  return warnings;
}

}  // namespace mend::io
