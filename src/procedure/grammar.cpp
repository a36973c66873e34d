#include <mend/procedure/grammar.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>

namespace mend::procedure {

std::string gbnf_grammar() {
  // Strict form: closed method list, node types and argument order; ids are quoted, durations in seconds.
  // What the grammar cannot say (does the parent exist, is the agent in the cell) the validator checks.
  return R"gbnf(# mend contingency handling procedure, code syntax (docs/procedures.md)
root            ::= "def " name "():\n" stmt{1,64}
stmt            ::= "    " (call | comment) "\n"
comment         ::= "# " [ -~]{0,120}
call            ::= add-node | add-agent-model | set-agent-state | export
add-node        ::= "toolset.add_node(" parent ", " ref ", " (atomic | composite) position? ")"
atomic          ::= "\"atomic\", agent=" ref ", duration=" seconds
composite       ::= "\"" ("sequential" | "parallel" | "independent") "\""
position        ::= ", position=" [0-9]{1,3}
add-agent-model ::= "toolset.add_agent_model(" ref ", " ref ", " seconds ")"
set-agent-state ::= "toolset.set_agent_state(" ref ", " ("\"available\"" | "\"unavailable\"" (", until=" seconds)?) ")"
export          ::= "toolset.export_new_htn()"
parent          ::= "planning_node" | ref
ref             ::= "\"" [a-zA-Z0-9_.-]{1,64} "\""
seconds         ::= [1-9] [0-9]{0,4} ("." [0-9]{1,2})?
name            ::= [a-zA-Z_] [a-zA-Z0-9_]{0,63}
)gbnf";
}

std::string ops_json_schema() {
  using nlohmann::ordered_json;
  const ordered_json id = {{"type", "string"}, {"pattern", "^[A-Za-z0-9_.-]{1,128}$"}};
  const ordered_json seconds = {{"type", "number"}, {"exclusiveMinimum", 0}, {"maximum", 28800}};
  ordered_json add_node = {
      {"type", "object"},
      {"description", "Add a node under parent (omit parent for the planning node) at position (default: last)."},
      {"properties",
       {{"op", {{"const", "add_node"}}},
        {"parent", id},
        {"id", id},
        {"type", {{"enum", {"sequential", "parallel", "independent", "atomic"}}}},
        {"agent", id},
        {"duration", seconds},
        {"position", {{"type", "integer"}, {"minimum", 0}, {"maximum", 999}}}}},
      {"required", {"op", "id", "type"}},
      {"additionalProperties", false}};
  ordered_json add_agent_model = {
      {"type", "object"},
      {"description", "One more agent able to do an atomic task, with its duration in seconds."},
      {"properties", {{"op", {{"const", "add_agent_model"}}}, {"task", id}, {"agent", id}, {"duration", seconds}}},
      {"required", {"op", "task", "agent", "duration"}},
      {"additionalProperties", false}};
  ordered_json set_agent_state = {
      {"type", "object"},
      {"description", "Make an agent available or unavailable (until: expected return time, seconds)."},
      {"properties",
       {{"op", {{"const", "set_agent_state"}}},
        {"agent", id},
        {"state", {{"enum", {"available", "unavailable"}}}},
        {"until", {{"type", "number"}, {"minimum", 0}}}}},
      {"required", {"op", "agent", "state"}},
      {"additionalProperties", false}};
  const ordered_json text = {{"type", "string"}, {"maxLength", 1000}};
  ordered_json schema = {
      {"$schema", "https://json-schema.org/draft/2020-12/schema"},
      {"$id", "https://mend.invalid/schemas/procedure-ops.json"},
      {"title", "mend contingency handling procedure (ops syntax)"},
      {"type", "object"},
      {"properties",
       {{"name", {{"type", "string"}, {"pattern", "^[A-Za-z_][A-Za-z0-9_]{0,127}$"}}},
        {"contingency",
         {{"type", "object"},
          {"properties",
           {{"name", text},
            {"category", {{"enum", {"agent", "task", "motion", "part", "misc"}}}},
            {"failed", text},
            {"agent", text},
            {"part", text},
            {"description", text}}},
          {"additionalProperties", false}}},
        {"operations",
         {{"type", "array"},
          {"minItems", 1},
          {"maxItems", 200},
          {"items", {{"oneOf", {add_node, add_agent_model, set_agent_state}}}}}}}},
      {"required", {"name", "operations"}},
      {"additionalProperties", false}};
  return schema.dump(2) + "\n";
}

}  // namespace mend::procedure

namespace mend::procedure {
namespace {

// Ids the grammars can carry as they are: the generic grammar's `ref` characters, so no escaping is needed
// in GBNF, in the code syntax's quotes or in JSON.
bool plain_id(std::string_view id) {
  if (id.empty() || id.size() > 64) return false;
  return std::ranges::all_of(id, [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-';
  });
}

// An id in double quotes, written inside a GBNF literal (\"id\"), and as a literal of its own.
std::string in_literal(std::string_view id) { return "\\\"" + std::string(id) + "\\\""; }
std::string gbnf_quoted(std::string_view id) { return "\"" + in_literal(id) + "\""; }

std::string join(const std::vector<std::string>& items, std::string_view separator) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : std::string(separator)) + item;
  return out;
}
std::string alternatives(const std::vector<std::string>& items) { return join(items, " | "); }

// "Screw not found!" -> "screw_not_found": the words of a name as an id part.
std::string id_part(std::string_view text) {
  std::string out;
  for (char c : text) {
    if (std::isalnum(static_cast<unsigned char>(c)) && static_cast<unsigned char>(c) < 128)
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    else if (!out.empty() && out.back() != '_')
      out += '_';
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  return out.substr(0, 40);
}

class Prober {
 public:
  Prober(const model::Cell& cell, const model::ExecutionState* state, const model::Contingency& contingency,
         const ValidateOptions& options)
      : cell_(cell), state_(state), options_(options) {
    procedure_.name = "probe";
    procedure_.contingency = contingency;
  }
  bool accepts(OperationKind op) {
    procedure_.operations = {Operation{std::move(op), {}}};
    return !validate(procedure_, cell_, state_, options_).has_errors();
  }

 private:
  const model::Cell& cell_;
  const model::ExecutionState* state_;
  const ValidateOptions& options_;
  Procedure procedure_;
};

constexpr std::size_t max_parents = 32;
constexpr std::size_t max_composites = 3;
constexpr std::size_t max_agent_models = 24;  // with 16 node lines an answer stays under ~5 500 characters
const std::string cell_seconds = "[1-9] [0-9]{0,3} (\".\" [0-9]{1,2})?";  // 1 s .. 9999.99 s, within one shift

}  // namespace

std::string procedure_name(const model::Contingency& contingency) {
  std::string words = id_part(!contingency.name.empty() ? contingency.name : contingency.failed);
  return "recovery_" + (words.empty() ? std::string("contingency") : words);
}

Vocabulary vocabulary(const model::Cell& cell, const model::ExecutionState* state,
                      const model::Contingency& contingency, std::string function_name,
                      const ValidateOptions& options) {
  Vocabulary v;
  v.function_name = std::move(function_name);
  Prober probe(cell, state, contingency, options);

  // New task ids end in a number above every number that ends a cell id with the same prefix: no clash.
  for (const model::Node& node : cell.nodes) {
    if (!node.name.starts_with(v.task_prefix)) continue;
    const std::size_t underscore = node.name.rfind('_');
    const std::string digits = underscore == std::string::npos ? "" : node.name.substr(underscore + 1);
    if (!digits.empty() && digits.size() <= 9 && std::ranges::all_of(digits, ::isdigit))
      v.first_number = std::max(v.first_number, std::stoll(digits) + 1);
  }
  const auto task_id = [&](std::string_view verb) {
    return v.task_prefix + std::string(verb) + "_probe_" + std::to_string(v.first_number);
  };
  for (std::string_view verb : known_verbs()) {
    if (is_transport_task(verb)) v.transport_verbs.emplace_back(verb);
    else if (verb != "move" && verb != "return") v.verbs.emplace_back(verb);  // those two travel with "_to"
  }
  v.verbs.emplace_back("move_away");  // an arm's motion, not a trip
  v.transport_verbs.emplace_back("move_to");
  v.transport_verbs.emplace_back("return_to");

  // Parents: planning_node and the composite nodes under the node it stands for.
  std::vector<std::string> candidates;
  if (const auto planning = resolve_planning_node(Procedure{.contingency = contingency}, cell, options))
    for (model::NodeId id : cell.preorder())
      if (cell.node(id).kind != model::NodeKind::atomic && cell.is_under(id, *planning) && id != *planning &&
          plain_id(cell.node(id).name) && candidates.size() < max_parents)
        candidates.push_back(cell.node(id).name);
  const auto atomic_under = [&](const NodeRef& parent, const std::string& agent, std::string_view verb) {
    return probe.accepts(AddNode{.parent = parent, .id = task_id(verb), .type = "atomic", .agent = agent,
                                 .duration = 1.0});
  };
  for (const model::Agent& agent : cell.agents) {
    if (!plain_id(agent.name)) continue;
    if (atomic_under({.planning_node = true}, agent.name, "pick")) v.agents.push_back(agent.name);
    if (atomic_under({.planning_node = true}, agent.name, "transport")) v.movers.push_back(agent.name);
  }
  v.planning_node = !v.agents.empty();
  if (!v.agents.empty())
    for (const std::string& parent : candidates)
      if (atomic_under({.name = parent}, v.agents.front(), "pick")) v.parents.push_back(parent);
  if (v.movers.empty()) v.transport_verbs.clear();

  // Composite ids from the contingency's name, none of them in the cell.
  std::string base = id_part(!contingency.name.empty() ? contingency.name
                             : !contingency.failed.empty() ? contingency.failed
                                                           : v.function_name);
  if (base.empty()) base = "handling";
  if (std::isdigit(static_cast<unsigned char>(base.back()))) base += "_steps";  // never like a task id's "_<n>"
  base = v.task_prefix + base;
  const auto taken = [&](const std::string& b) {
    for (std::size_t k = 1; k <= max_composites; ++k)
      if (cell.find_node(k == 1 ? b : b + "-" + std::to_string(k))) return true;
    return false;
  };
  while (taken(base)) base += "-new";
  for (std::size_t k = 1; k <= max_composites; ++k) v.composite_ids.push_back(k == 1 ? base : base + "-" + std::to_string(k));

  // Agent models: the failed node's tasks first, then the rest of the cell.
  std::vector<model::NodeId> tasks;
  if (const auto failed = cell.find_node(contingency.failed)) tasks = cell.atomic_tasks(*failed);
  for (model::NodeId id : cell.atomic_tasks())
    if (std::ranges::find(tasks, id) == tasks.end()) tasks.push_back(id);
  for (model::NodeId task : tasks) {
    if (!plain_id(cell.node(task).name)) continue;
    for (const model::Agent& agent : cell.agents)
      if (v.agent_models.size() < max_agent_models && plain_id(agent.name) &&
          probe.accepts(AddAgentModel{.task = cell.node(task).name, .agent = agent.name, .duration = 1.0}))
        v.agent_models.emplace_back(cell.node(task).name, agent.name);
  }
  for (const model::Agent& agent : cell.agents) {
    if (!plain_id(agent.name)) continue;
    if (probe.accepts(SetAgentState{.agent = agent.name, .state = "unavailable"})) v.may_become_unavailable.push_back(agent.name);
    if (probe.accepts(SetAgentState{.agent = agent.name, .state = "available"})) v.may_become_available.push_back(agent.name);
  }
  const double now = state ? state->now : 0.0;
  v.until_digits = now >= 1 ? static_cast<int>(std::to_string(static_cast<long long>(now)).size()) : 0;
  return v;
}

std::string gbnf_grammar(const Vocabulary& v) {
  // Rules: s-K-I is the rest of the node section after I node lines with K composites added; am-J / st-J
  // the agent models / agent states from entry J on (each entry at most once, in order); "-ne" forms are
  // the non-empty ones, so the function holds at least one call.
  std::string g = "# mend contingency handling procedure for one cell and contingency (docs/procedures.md)\n";
  const std::size_t n = v.max_node_lines;
  const bool nodes = !v.agents.empty() && (v.planning_node || !v.parents.empty()) && n > 0;
  const std::size_t k_max = std::min(max_composites, v.composite_ids.size());
  const std::size_t m = v.agent_models.size();
  std::vector<std::string> state_lines;  // one per agent: its state may change once
  std::vector<std::string> state_agents = v.may_become_unavailable;
  for (const auto& agent : v.may_become_available)
    if (std::ranges::find(state_agents, agent) == state_agents.end()) state_agents.push_back(agent);
  for (const auto& agent : state_agents) {
    std::vector<std::string> states;
    if (std::ranges::find(v.may_become_unavailable, agent) != v.may_become_unavailable.end())
      states.push_back("\"\\\"unavailable\\\"\" (\", until=\" until)?");
    if (std::ranges::find(v.may_become_available, agent) != v.may_become_available.end())
      states.push_back("\"\\\"available\\\"\"");
    state_lines.push_back("\"    toolset.set_agent_state(" + in_literal(agent) + ", \" (" + alternatives(states) +
                          ") \")\\n\"");
  }
  std::vector<std::string> first;
  if (nodes) first.push_back("s-first");
  if (m > 0) first.push_back("am-ne-0");
  if (!state_lines.empty()) first.push_back("st-ne-0");
  if (first.empty()) first.push_back("\"    # nothing can be added in this cell\\n\"");  // validation says why
  g += "root ::= \"def " + v.function_name + "():\\n\" comment{0,2} (" + alternatives(first) + ")\n";
  g += "comment ::= \"    # \" [ -~]{0,80} \"\\n\"\n";  // printable ASCII: byte tokens cannot break UTF-8
  g += "seconds ::= " + cell_seconds + "\n";
  g += "until ::= [1-9] [0-9]{" + std::to_string(v.until_digits) + "," + std::to_string(v.until_digits + 3) + "}\n";
  g += "words ::= (\"_\" [a-z0-9]{1,12}){0,3}\n";
  const auto names = [](const std::vector<std::string>& ids) {
    std::vector<std::string> out;
    for (const auto& id : ids) out.push_back(gbnf_quoted(id));
    return alternatives(out);
  };
  if (nodes) {
    g += "agent ::= " + names(v.agents) + "\n";
    if (!v.movers.empty()) g += "mover ::= " + names(v.movers) + "\n";
    std::vector<std::string> verb_literals, transport_literals;
    for (const auto& verb : v.verbs) verb_literals.push_back("\"" + verb + "\"");
    for (const auto& verb : v.transport_verbs) transport_literals.push_back("\"" + verb + "\"");
    g += "verb ::= " + alternatives(verb_literals) + "\n";
    if (!v.movers.empty()) g += "transport-verb ::= " + alternatives(transport_literals) + "\n";
    g += "ctype ::= \"\\\"sequential\\\"\" | \"\\\"parallel\\\"\" | \"\\\"independent\\\"\"\n";
    for (std::size_t k = 0; k <= k_max; ++k) {
      std::vector<std::string> parents;
      if (v.planning_node) parents.push_back("\"planning_node\"");
      for (const auto& p : v.parents) parents.push_back(gbnf_quoted(p));
      for (std::size_t j = 0; j < k; ++j) parents.push_back(gbnf_quoted(v.composite_ids[j]));
      g += "parent-" + std::to_string(k) + " ::= " + alternatives(parents) + "\n";
    }
    for (std::size_t i = 0; i < n; ++i) {
      const std::string number = std::to_string(v.first_number + static_cast<long long>(i));
      std::string task = "verb words \"_" + number + "\\\", \\\"atomic\\\", agent=\" agent";
      if (!v.movers.empty()) task = "(" + task + ") | (transport-verb words \"_" + number +
                                    "\\\", \\\"atomic\\\", agent=\" mover)";
      g += "task-" + std::to_string(i) + " ::= \"\\\"" + v.task_prefix + "\" (" + task + ") \", duration=\" seconds \")\\n\"\n";
    }
    const auto atomic = [&](const std::string& parent, std::size_t i) {
      return "\"    toolset.add_node(\" " + parent + " \", \" task-" + std::to_string(i);
    };
    const auto line = [&](std::size_t k, std::size_t i) {  // the alternatives of node line i with k composites
      std::vector<std::string> alts;
      alts.push_back(atomic("parent-" + std::to_string(k), i) + " s-" + std::to_string(k) + "-" + std::to_string(i + 1));
      if (k < k_max && i + 1 < n)
        alts.push_back("\"    toolset.add_node(\" parent-" + std::to_string(k) + " \", " +
                       in_literal(v.composite_ids[k]) +
                       ", \" ctype \")\\n\" " + atomic(gbnf_quoted(v.composite_ids[k]), i + 1) + " s-" +
                       std::to_string(k + 1) + "-" + std::to_string(i + 2));
      return alts;
    };
    const std::string after_nodes = m > 0 ? "am-0" : !state_lines.empty() ? "st-0" : "\"\"";
    g += "s-first ::= " + alternatives(line(0, 0)) + "\n";
    for (std::size_t k = 0; k <= k_max; ++k)
      for (std::size_t i = 1; i <= n; ++i) {
        std::vector<std::string> alts = i < n ? line(k, i) : std::vector<std::string>{};
        alts.push_back(after_nodes);
        g += "s-" + std::to_string(k) + "-" + std::to_string(i) + " ::= " + alternatives(alts) + "\n";
      }
  }
  const std::string after_models = !state_lines.empty() ? "st-0" : "\"\"";
  for (std::size_t j = 0; j < m; ++j) {
    const auto& [task, agent] = v.agent_models[j];
    const std::string entry = "\"    toolset.add_agent_model(\\\"" + task + "\\\", \\\"" + agent + "\\\", \" seconds \")\\n\"";
    const std::string next = j + 1 < m ? "am-" + std::to_string(j + 1) : after_models;
    g += "am-" + std::to_string(j) + " ::= " + entry + " " + next + " | " + next + "\n";
    g += "am-ne-" + std::to_string(j) + " ::= " + entry + " " + next +
         (j + 1 < m ? " | am-ne-" + std::to_string(j + 1) : "") + "\n";
  }
  for (std::size_t j = 0; j < state_lines.size(); ++j) {
    const std::string next = j + 1 < state_lines.size() ? "st-" + std::to_string(j + 1) : "\"\"";
    g += "st-" + std::to_string(j) + " ::= " + state_lines[j] + " " + next + " | " + next + "\n";
    g += "st-ne-" + std::to_string(j) + " ::= " + state_lines[j] + " " + next +
         (j + 1 < state_lines.size() ? " | st-ne-" + std::to_string(j + 1) : "") + "\n";
  }
  return g;
}

namespace {

using nlohmann::ordered_json;

// The pieces the ops and tree schemas share, closed to one vocabulary.
struct SchemaParts {
  explicit SchemaParts(const Vocabulary& v) : v(v) {
    parents = v.parents;
    parents.insert(parents.end(), v.composite_ids.begin(), v.composite_ids.end());
    for (const auto& [task, agent] : v.agent_models) {
      if (std::ranges::find(model_tasks, task) == model_tasks.end()) model_tasks.push_back(task);
      if (std::ranges::find(model_agents, agent) == model_agents.end()) model_agents.push_back(agent);
    }
    state_agents = v.may_become_unavailable;
    for (const auto& agent : v.may_become_available)
      if (std::ranges::find(state_agents, agent) == state_agents.end()) state_agents.push_back(agent);
  }
  static ordered_json one_of(const std::vector<std::string>& ids) { return {{"enum", ids}}; }
  static ordered_json seconds() { return {{"type", "number"}, {"exclusiveMinimum", 0}, {"maximum", 9999}}; }
  [[nodiscard]] ordered_json task_id(const std::vector<std::string>& verbs) const {
    return {{"type", "string"},
            {"pattern", "^" + v.task_prefix + "(" + join(verbs, "|") + ")(_[a-z0-9]{1,12}){0,3}_[0-9]{1,12}$"}};
  }
  // The properties of an agent model and of an agent state, `extra` first (the ops syntax's "op").
  [[nodiscard]] ordered_json agent_model(ordered_json extra) const {
    extra["task"] = one_of(model_tasks);
    extra["agent"] = one_of(model_agents);
    extra["duration"] = seconds();
    return extra;
  }
  [[nodiscard]] ordered_json agent_state(ordered_json extra) const {
    extra["agent"] = one_of(state_agents);
    extra["state"] = {{"enum", {"available", "unavailable"}}};
    return extra;
  }
  static ordered_json object(ordered_json properties, ordered_json required) {
    return {{"type", "object"}, {"properties", std::move(properties)}, {"required", std::move(required)},
            {"additionalProperties", false}};
  }

  const Vocabulary& v;
  std::vector<std::string> parents, model_tasks, model_agents, state_agents;
};

}  // namespace

std::string ops_json_schema(const Vocabulary& v) {
  const SchemaParts parts(v);
  const ordered_json add_node = {{"op", {{"const", "add_node"}}}, {"parent", SchemaParts::one_of(parts.parents)}};
  ordered_json items = ordered_json::array();
  const auto atomic = [&](const std::vector<std::string>& verbs, const std::vector<std::string>& agents) {
    ordered_json properties = add_node;
    properties["id"] = parts.task_id(verbs);
    properties["type"] = {{"const", "atomic"}};
    properties["agent"] = SchemaParts::one_of(agents);
    properties["duration"] = SchemaParts::seconds();
    return SchemaParts::object(properties, v.planning_node ? ordered_json{"op", "id", "type", "agent", "duration"}
                                                           : ordered_json{"op", "parent", "id", "type", "agent", "duration"});
  };
  if (!v.agents.empty()) {
    items.push_back(atomic(v.verbs, v.agents));
    if (!v.movers.empty()) items.push_back(atomic(v.transport_verbs, v.movers));
    ordered_json properties = add_node;
    properties["id"] = SchemaParts::one_of(v.composite_ids);
    properties["type"] = {{"enum", {"sequential", "parallel", "independent"}}};
    items.push_back(SchemaParts::object(properties, {"op", "id", "type"}));
  }
  if (!v.agent_models.empty())
    items.push_back(SchemaParts::object(parts.agent_model({{"op", {{"const", "add_agent_model"}}}}),
                                        {"op", "task", "agent", "duration"}));
  if (!parts.state_agents.empty())
    items.push_back(
        SchemaParts::object(parts.agent_state({{"op", {{"const", "set_agent_state"}}}}), {"op", "agent", "state"}));
  ordered_json schema = {
      {"$schema", "https://json-schema.org/draft/2020-12/schema"},
      {"title", "mend contingency handling procedure for one cell and contingency (ops syntax)"},
      {"type", "object"},
      {"properties",
       {{"name", {{"const", v.function_name}}},
        {"operations", {{"type", "array"}, {"minItems", 1}, {"maxItems", 64}, {"items", {{"oneOf", items}}}}}}},
      {"required", {"name", "operations"}},
      {"additionalProperties", false}};
  return schema.dump(2) + "\n";
}

std::string tree_json_schema(const Vocabulary& v) {
  const SchemaParts parts(v);
  // A node of the policy: an atomic task, or a composite node with the vocabulary's ids and children of either
  // kind. A top node may name its parent; a nested one is under the node it is written in.
  const auto nodes = [&](bool top) {
    ordered_json kinds = ordered_json::array();
    const auto with_parent = [&](ordered_json properties) {
      if (top) properties["parent"] = SchemaParts::one_of(parts.parents);
      return properties;
    };
    const auto atomic = [&](const std::vector<std::string>& verbs, const std::vector<std::string>& agents) {
      return SchemaParts::object(with_parent({{"id", parts.task_id(verbs)},
                                              {"type", {{"const", "atomic"}}},
                                              {"agent", SchemaParts::one_of(agents)},
                                              {"duration", SchemaParts::seconds()}}),
                                 {"id", "type", "agent", "duration"});
    };
    kinds.push_back(atomic(v.verbs, v.agents));
    if (!v.movers.empty()) kinds.push_back(atomic(v.transport_verbs, v.movers));
    kinds.push_back(SchemaParts::object(
        with_parent({{"id", SchemaParts::one_of(v.composite_ids)},
                     {"type", {{"enum", {"sequential", "parallel", "independent"}}}},
                     {"children",
                      {{"type", "array"}, {"minItems", 1}, {"maxItems", v.max_node_lines}, {"items", {{"$ref", "#/$defs/node"}}}}}}),
        {"id", "type", "children"}));
    return ordered_json{{"anyOf", kinds}};
  };
  ordered_json entry = {{"policy", v.agents.empty() ? ordered_json{{"type", "array"}, {"maxItems", 0}}
                                                    : ordered_json{{"$ref", "#/$defs/top"}}}};
  if (!v.agent_models.empty())
    entry["agent_models"] = {{"type", "array"},
                             {"maxItems", v.agent_models.size()},
                             {"items", SchemaParts::object(parts.agent_model({}), {"task", "agent", "duration"})}};
  if (!parts.state_agents.empty()) {
    ordered_json state = parts.agent_state({});
    state["until"] = SchemaParts::seconds();
    entry["agent_states"] = {{"type", "array"},
                             {"maxItems", parts.state_agents.size()},
                             {"items", SchemaParts::object(state, {"agent", "state"})}};
  }
  ordered_json schema = {
      {"$schema", "https://json-schema.org/draft/2020-12/schema"},
      {"title", "mend contingency handling procedure for one cell and contingency (tree syntax)"},
      {"type", "object"},
      {"properties", {{v.function_name, SchemaParts::object(entry, {"policy"})}}},
      {"required", {v.function_name}},
      {"additionalProperties", false}};
  if (!v.agents.empty()) schema["$defs"] = {{"top", nodes(true)}, {"node", nodes(false)}};
  return schema.dump(2) + "\n";
}

}  // namespace mend::procedure
