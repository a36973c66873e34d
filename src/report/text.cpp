#include <mend/report/text.hpp>

#include <mend/model/number.hpp>

#include <array>
#include <optional>

namespace mend::report {

std::string task_status_text(const model::Cell& cell, const model::ExecutionState& state, model::NodeId task) {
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

std::string task_counts_text(const model::Cell& cell, const model::ExecutionState& state) {
  std::array<std::size_t, 4> counts{};  // indexed by TaskStatus
  for (model::NodeId id : cell.atomic_tasks()) ++counts[static_cast<std::size_t>(state.status(id))];
  using S = model::TaskStatus;
  auto n = [&](S s) { return std::to_string(counts[static_cast<std::size_t>(s)]); };
  return n(S::done) + " done, " + n(S::running) + " running, " + n(S::failed) + " failed, " + n(S::pending) +
         " pending";
}

std::vector<int> node_depths(const model::Cell& cell, const std::vector<model::NodeId>& preorder) {
  std::vector<int> depth(cell.nodes.size(), 0);
  for (model::NodeId id : preorder)
    for (model::NodeId child : cell.node(id).children) depth.at(child.index()) = depth[id.index()] + 1;
  return depth;
}

std::vector<std::string> blocked_text(const model::Cell& cell, const schedule::Schedule& schedule) {
  std::vector<std::string> out;
  for (const auto& b : schedule.blocked) out.push_back(cell.path(b.task) + ": " + b.reason);
  return out;
}

std::vector<std::string> diff_lines(const procedure::Diff& d) {
  std::vector<std::string> out;
  for (const auto& n : d.added_nodes) {
    std::string line = "+ " + n.path + " (" + n.kind + ", position " + std::to_string(n.position);
    if (n.agent) line += ", " + *n.agent + " " + model::format_number(n.duration.value_or(0)) + " s";
    out.push_back(line + ")");
  }
  for (const auto& m : d.agent_models)
    out.push_back("+ model " + m.task + ": " + m.agent + " " + model::format_number(m.duration) + " s");
  for (const auto& s : d.agent_states)
    out.push_back("~ agent " + s.agent + ": " + s.from + " -> " + s.to +
                  (s.until ? " until " + model::format_number(*s.until) : std::string()));
  return out;
}

}  // namespace mend::report
