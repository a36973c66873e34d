#include <mend/model/validate.hpp>
#include <mend/model/id_text.hpp>

#include <mend/model/number.hpp>

#include <cmath>
#include <unordered_map>

namespace mend::model {
namespace {

void check_duplicates(const Cell& cell, Diagnostics& out) {
  std::unordered_map<std::string, NodeId> first_node;
  for (NodeId id : cell.preorder()) {
    const Node& n = cell.node(id);
    auto [it, inserted] = first_node.try_emplace(n.name, id);
    if (!inserted)
      out.error("duplicate-id",
                "node id '" + n.name + "' is used twice (first at " + cell.path(it->second) +
                    (cell.node(it->second).mark.known() ? ", " + cell.node(it->second).mark.str() : "") + ")",
                n.mark, cell.path(id), "give every node a unique id");
  }
  std::unordered_map<std::string, std::size_t> first_agent;
  for (std::size_t i = 0; i < cell.agents.size(); ++i) {
    const Agent& a = cell.agents[i];
    if (!first_agent.try_emplace(a.name, i).second)
      out.error("duplicate-agent", "agent id '" + a.name + "' is declared twice", a.mark, {},
                "remove or rename one of the declarations");
  }
  std::unordered_map<std::string, std::size_t> first_part;
  for (std::size_t i = 0; i < cell.parts.size(); ++i) {
    const Part& p = cell.parts[i];
    if (!first_part.try_emplace(p.name, i).second)
      out.error("duplicate-part", "part id '" + p.name + "' is declared twice", p.mark, {},
                "remove or rename one of the declarations");
  }
}

// An id for a message: control characters escaped, cut to a readable length.
std::string shown_id(std::string_view id) {
  std::string out;
  for (std::size_t i = 0; i < id.size() && out.size() < 60; ++i) {
    const auto c = static_cast<unsigned char>(id[i]);
    if (c < 0x20 || c == 0x7F) {
      static constexpr char hex[] = "0123456789abcdef";
      out += std::string("\\x") + hex[c >> 4] + hex[c & 0xF];
    } else {
      out += id[i];
    }
  }
  // Not cut inside a UTF-8 sequence: messages stay UTF-8.
  if (out.size() < id.size()) {
    while (!out.empty() && (static_cast<unsigned char>(out.back()) & 0xC0) == 0x80) out.pop_back();
    if (!out.empty() && static_cast<unsigned char>(out.back()) >= 0xC0) out.pop_back();
    out += "...";
  }
  return out;
}

// Every id follows the one rule of model/id_text.hpp (the empty id keeps its own code).
void check_ids(const Cell& cell, Diagnostics& out) {
  auto check = [&](std::string_view what, const std::string& id, const SourceMark& mark, const std::string& path) {
    if (auto problem = id_problem(id))
      out.error(id.empty() ? "empty-id" : "bad-id",
                std::string(what) + " id '" + shown_id(id) + "' " + *problem, mark, path,
                "ids are 1 to " + std::to_string(max_id_bytes) +
                    " bytes of UTF-8 text without control characters (no tabs or line breaks)");
  };
  for (NodeId id : cell.preorder()) check("node", cell.node(id).name, cell.node(id).mark, cell.path(id));
  for (const Agent& a : cell.agents) check("agent", a.name, a.mark, {});
  for (const Part& p : cell.parts) check("part", p.name, p.mark, {});
  for (const Station& s : cell.stations) check("station", s.name, s.mark, {});
}

void check_duration(const Cell& cell, NodeId id, const Capability& c, const ValidationOptions& options,
                    Diagnostics& out) {
  const Node& n = cell.node(id);
  const std::string who = c.agent.valid() && c.agent.index() < cell.agents.size() ? cell.agent(c.agent).name : "?";
  const SourceMark& mark = c.mark.known() ? c.mark : n.mark;
  if (!c.duration) {
    out.error("missing-duration", "task '" + n.name + "': agent '" + who + "' is capable but has no duration", mark,
              cell.path(id), "give agent '" + who + "' a duration for this task, or remove it from the capable agents");
    return;
  }
  const Duration& d = *c.duration;
  const double mean = d.mean();
  if (!std::isfinite(mean) || mean < 0 || (mean == 0 && !options.allow_zero_durations)) {
    out.error("non-positive-duration",
              "task '" + n.name + "': duration for agent '" + who + "' is " + format_number(mean) + " s", mark,
              cell.path(id), "durations must be finite and greater than 0 seconds");
  }
  if ((d.kind == Duration::Kind::uniform && d.b < d.a) ||
      ((d.kind == Duration::Kind::normal || d.kind == Duration::Kind::lognormal) && d.b < 0)) {
    out.error("bad-distribution", "task '" + n.name + "': the duration distribution for agent '" + who +
                                      "' has a negative spread or low > high",
              mark, cell.path(id), "uniform needs low <= high; normal/lognormal need stddev >= 0");
  }
}

}  // namespace

Diagnostics validate(const Cell& cell, const ValidationOptions& options) {
  Diagnostics out;
  if (!cell.root.valid() || cell.root.index() >= cell.nodes.size()) {
    out.error("no-root", "the cell has no HTN root node", {}, {}, "define the HTN with a root node");
    return out;
  }
  check_duplicates(cell, out);
  check_ids(cell, out);
  for (NodeId id : cell.preorder()) {
    const Node& n = cell.node(id);
    if (n.kind == NodeKind::atomic) {
      if (!n.children.empty())
        out.error("atomic-with-children", "atomic task '" + n.name + "' has children", n.mark, cell.path(id),
                  "make it a composite node (sequential/parallel/independent) or remove its children");
      if (n.capabilities.empty())
        out.error("no-capable-agent", "atomic task '" + n.name + "' has no capable agent", n.mark, cell.path(id),
                  "list at least one agent with a duration for this task in the task model");
      for (const Capability& c : n.capabilities) {
        if (!c.agent.valid() || c.agent.index() >= cell.agents.size()) {
          out.error("unknown-agent", "task '" + n.name + "' names an agent that is not in the cell", c.mark,
                    cell.path(id), "declare the agent or remove it from the task");
          continue;
        }
        check_duration(cell, id, c, options, out);
      }
    } else if (n.children.empty()) {
      out.error("empty-composite", std::string(to_string(n.kind)) + " node '" + n.name + "' has no children", n.mark,
                cell.path(id), "add children or make it an atomic task with a capable agent");
    }
  }
  // Extra orderings must join two different atomic tasks of this cell.
  for (const Precedence& p : cell.precedences) {
    const bool ok_before = p.before.valid() && p.before.index() < cell.nodes.size();
    const bool ok_after = p.after.valid() && p.after.index() < cell.nodes.size();
    if (!ok_before || !ok_after) {
      out.error("bad-precedence", "a precedence names a node that is not in the cell", {}, {},
                "make both ends atomic tasks of the HTN");
      continue;
    }
    const std::string text = cell.node(p.before).name + " -> " + cell.node(p.after).name;
    if (p.before == p.after || cell.node(p.before).kind != NodeKind::atomic ||
        cell.node(p.after).kind != NodeKind::atomic)
      out.error("bad-precedence", "precedence " + text + " must join two different atomic tasks",
                cell.node(p.after).mark, cell.path(p.after), "make both ends atomic tasks of the HTN");
  }
  return out;
}

}  // namespace mend::model
