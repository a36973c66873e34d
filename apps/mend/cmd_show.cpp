// mend show CELL: the HTN as an indented tree (kinds, capable agents and durations), then a summary line.
#include "cell_options.hpp"

#include <mend/io/state_io.hpp>
#include <mend/model/number.hpp>
#include <mend/model/summary.hpp>
#include <mend/schedule/bounds.hpp>

#include <iostream>
#include <memory>

namespace mend::cli {
namespace {

struct ShowOptions {
  CellSource source;
  bool json = false;
  bool summary_only = false;
  int max_depth = -1;  // -1: the whole tree
  std::string state;   // execution-state file: task states are shown beside the tasks
};

std::string duration_text(const model::Duration& d) {
  using K = model::Duration::Kind;
  const std::string a = model::format_number(d.a);
  const std::string b = model::format_number(d.b);
  switch (d.kind) {
    case K::deterministic: return a + " s";
    case K::uniform: return "uniform(" + a + ", " + b + ") s";
    case K::normal: return "normal(" + a + ", " + b + ") s";
    case K::lognormal: return "lognormal(" + a + ", " + b + ") s";
  }
  return a + " s";
}

std::string capabilities_text(const model::Cell& cell, const model::Node& n) {
  std::string out;
  for (const model::Capability& c : n.capabilities) {
    if (!out.empty()) out += ", ";
    out += c.agent.valid() && c.agent.index() < cell.agents.size() ? cell.agent(c.agent).name : "?";
    out += " " + (c.duration ? duration_text(*c.duration) : std::string("(no duration)"));
  }
  return out;
}

// "done by arm1, 0-4 s" / "running on arm1 since 12 s" / "failed on arm1 at 3 s" / "pending".
std::string status_text(const model::Cell& cell, const model::ExecutionState& state, model::NodeId task) {
  auto it = state.tasks.find(task);
  if (it == state.tasks.end()) return "pending";
  const model::TaskProgress& p = it->second;
  const std::string who = p.agent.valid() && p.agent.index() < cell.agents.size() ? cell.agent(p.agent).name : "?";
  auto at = [](const std::optional<double>& t) { return t ? model::format_number(*t) : std::string("?"); };
  switch (p.status) {
    case model::TaskStatus::done: return "done by " + who + ", " + at(p.start) + "-" + at(p.end) + " s";
    case model::TaskStatus::running: return "running on " + who + " since " + at(p.start) + " s";
    case model::TaskStatus::failed: return "failed on " + who + (p.end ? " at " + at(p.end) + " s" : std::string());
    case model::TaskStatus::pending: break;
  }
  return "pending";
}

// Depth of every node reachable from the root, by walking the pre-order (a parent precedes its children).
std::vector<int> depths(const model::Cell& cell, const std::vector<model::NodeId>& order) {
  std::vector<int> depth(cell.nodes.size(), 0);
  for (model::NodeId id : order)
    for (model::NodeId child : cell.node(id).children) depth.at(child.index()) = depth[id.index()] + 1;
  return depth;
}

nlohmann::json duration_json(const model::Duration& d) {
  nlohmann::json j{{"kind", std::string(model::to_string(d.kind))}, {"mean", d.mean()}};
  if (d.kind == model::Duration::Kind::deterministic) {
    j["seconds"] = d.a;
  } else if (d.kind == model::Duration::Kind::uniform) {
    j["low"] = d.a;
    j["high"] = d.b;
  } else {
    j["stddev"] = d.b;
  }
  return j;
}

nlohmann::json summary_json(const model::Summary& s) {
  nlohmann::json j{{"nodes", s.nodes},
                   {"atomic", s.atomic},
                   {"internal", s.internal()},
                   {"sequential", s.sequential},
                   {"parallel", s.parallel},
                   {"independent", s.independent},
                   {"agents", s.agents},
                   {"humans", s.humans},
                   {"robots", s.robots},
                   {"mobiles", s.mobiles},
                   {"unavailable_agents", s.unavailable_agents},
                   {"parts", s.parts},
                   {"stations", s.stations},
                   {"contingency_stations", s.contingency_stations},
                   {"multi_agent_tasks", s.multi_agent_tasks},
                   {"random_durations", s.random_durations},
                   {"tasks_without_duration", s.tasks_without_duration},
                   {"duration_sum", s.duration_sum}};
  if (s.critical_path) j["critical_path"] = *s.critical_path;
  return j;
}

// The tree as a flat pre-order list (depth and parent given), so any depth of HTN serialises without recursion.
nlohmann::json tree_json(const model::Cell& cell, const std::vector<model::NodeId>& order,
                         const std::vector<int>& depth, int max_depth, const model::ExecutionState* state) {
  nlohmann::json nodes = nlohmann::json::array();
  for (model::NodeId id : order) {
    if (max_depth >= 0 && depth[id.index()] > max_depth) continue;
    const model::Node& n = cell.node(id);
    nlohmann::json j{{"id", n.name},
                     {"kind", std::string(model::to_string(n.kind))},
                     {"depth", depth[id.index()]},
                     {"path", cell.path(id)}};
    if (n.parent.valid()) j["parent"] = cell.node(n.parent).name;
    if (n.kind == model::NodeKind::atomic) {
      nlohmann::json caps = nlohmann::json::array();
      for (const model::Capability& c : n.capabilities) {
        nlohmann::json cj{{"agent", c.agent.valid() && c.agent.index() < cell.agents.size()
                                        ? cell.agent(c.agent).name
                                        : std::string("?")}};
        if (c.duration) cj["duration"] = duration_json(*c.duration);
        caps.push_back(std::move(cj));
      }
      j["capable"] = std::move(caps);
      if (state) {
        j["status"] = std::string(model::to_string(state->status(id)));
        j["status_text"] = status_text(cell, *state, id);
      }
      nlohmann::json parts = nlohmann::json::array();
      for (model::PartId p : n.parts)
        if (p.valid() && p.index() < cell.parts.size()) parts.push_back(cell.part(p).name);
      if (!parts.empty()) j["parts"] = std::move(parts);
    } else {
      j["children"] = n.children.size();
    }
    if (n.mark.line > 0) j["line"] = n.mark.line;
    nodes.push_back(std::move(j));
  }
  return nodes;
}

nlohmann::json agents_json(const model::Cell& cell) {
  nlohmann::json agents = nlohmann::json::array();
  for (const model::Agent& a : cell.agents) {
    nlohmann::json j{{"id", a.name},
                     {"kind", std::string(model::to_string(a.kind))},
                     {"state", std::string(model::to_string(a.state))}};
    if (a.station) j["station"] = *a.station;
    agents.push_back(std::move(j));
  }
  return agents;
}

// "3 done, 1 running, 0 failed, 90 pending"
std::string state_counts(const model::Cell& cell, const model::ExecutionState& state) {
  std::size_t counts[4] = {0, 0, 0, 0};  // indexed by TaskStatus
  for (model::NodeId id : cell.atomic_tasks()) ++counts[static_cast<std::size_t>(state.status(id))];
  using S = model::TaskStatus;
  auto n = [&](S s) { return std::to_string(counts[static_cast<std::size_t>(s)]); };
  return n(S::done) + " done, " + n(S::running) + " running, " + n(S::failed) + " failed, " + n(S::pending) +
         " pending";
}

nlohmann::json state_json(const model::Cell& cell, const model::ExecutionState& state) {
  nlohmann::json away = nlohmann::json::array();
  for (const model::Unavailability& u : state.unavailable) {
    nlohmann::json j{{"agent", cell.agent(u.agent).name}, {"from", u.from}};
    if (u.until) j["until"] = *u.until;
    away.push_back(std::move(j));
  }
  return {{"now", state.now}, {"tasks", state_counts(cell, state)}, {"unavailable", away}};
}

void print_tree(std::ostream& out, const model::Cell& cell, const std::vector<model::NodeId>& order,
                const std::vector<int>& depth, int max_depth, const model::ExecutionState* state) {
  for (model::NodeId id : order) {
    const int d = depth[id.index()];
    if (max_depth >= 0 && d > max_depth) continue;
    const model::Node& n = cell.node(id);
    out << std::string(static_cast<std::size_t>(d) * 2, ' ') << n.name;
    if (n.kind == model::NodeKind::atomic) {
      out << "  [" << capabilities_text(cell, n) << "]";
      if (state) out << "  " << status_text(cell, *state, id);
    }
    else
      out << "  (" << model::to_string(n.kind) << ", " << n.children.size() << " children)";
    out << "\n";
  }
}

int run(const ShowOptions& o, const GlobalOptions& global) {
  auto refs = cells(o.source, CellArity::one);
  if (!refs) return report_usage("show", refs.error(), o.json);
  const CellRef& ref = refs->front();
  auto loaded = load(ref, o.source, global);
  if (!loaded) return report_error(ref.label, loaded.error(), o.json);
  const model::Cell& cell = loaded->cell;
  std::optional<model::ExecutionState> state;
  if (!o.state.empty()) {
    auto read = io::read_state(o.state, cell);
    if (!read) return report_error(o.state, read.error(), o.json);
    state = std::move(*read);
  }
  const model::ExecutionState* shown_state = state ? &*state : nullptr;

  model::Summary summary = model::summarize(cell);
  summary.critical_path = schedule::critical_path_length(cell);
  const auto order = cell.preorder();
  const auto depth = depths(cell, order);

  if (o.json) {
    nlohmann::json j{{"cell", ref.label},
                     {"name", cell.name},
                     {"ok", true},
                     {"exit_code", static_cast<int>(ok)},
                     {"summary", summary_json(summary)},
                     {"agents", agents_json(cell)},
                     {"warnings", to_json(loaded->diagnostics)}};
    if (!o.summary_only) j["nodes"] = tree_json(cell, order, depth, o.max_depth, shown_state);
    if (state) j["state"] = state_json(cell, *state);
    std::cout << dump(j) << "\n";
    return ok;
  }
  // The tree is what was asked for; the warnings themselves are `mend validate`'s job.
  if (const auto n = loaded->diagnostics.warning_count(); n > 0)
    std::cerr << ref.label << ": " << n << (n == 1 ? " warning" : " warnings")
              << " while reading (`mend validate` lists them)\n";
  if (!o.summary_only) {
    print_tree(std::cout, cell, order, depth, o.max_depth, shown_state);
    std::cout << "\n";
  }
  if (state) {
    std::cout << "state: now " << model::format_number(state->now) << " s; " << state_counts(cell, *state);
    for (const model::Unavailability& u : state->unavailable)
      std::cout << "; " << cell.agent(u.agent).name << " away from " << model::format_number(u.from) << " s"
                << (u.until ? " until " + model::format_number(*u.until) + " s" : std::string(", return unknown"));
    std::cout << "\n";
  }
  std::cout << (cell.name.empty() ? ref.label : cell.name) << ": " << model::summary_line(summary) << "\n";
  return ok;
}

const Registration registration{Command{
    "show",
    [](CLI::App& app, const GlobalOptions& global) -> std::function<int()> {
      app.description("Print a cell's HTN tree and a summary line (counts, durations, critical path)");
      app.footer(
          "Print a cell's HTN as a tree (node kinds; for each task its capable agents and durations), then one "
          "summary line: nodes, atomic and internal by kind, agents by kind, parts, stations, sum of durations "
          "(fastest agent per task), critical path.\n"
          "Exit codes: 0 shown, 1 the cell has problems (run `mend validate`), 2 unreadable input or bad usage.");
      auto o = std::make_shared<ShowOptions>();
      add_cell_options(app, o->source, CellArity::one);
      app.add_flag("--json", o->json, "Print one JSON object: {cell, name, summary, agents, nodes (pre-order, with "
                                      "depth, path, parent, capable agents), warnings}");
      app.add_flag("-s,--summary", o->summary_only, "Print only the summary line");
      app.add_option("--depth", o->max_depth, "Show the tree down to this depth only (root = 0)")
          ->check(CLI::NonNegativeNumber);
      app.add_option("--state", o->state,
                     "Execution-state file (docs/state-format.md): show each task's status and the agents away");
      return [o, &global] { return run(*o, global); };
    },
    20}};

}  // namespace
}  // namespace mend::cli
