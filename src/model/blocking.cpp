#include <mend/model/blocking.hpp>

namespace mend::model {
namespace {

// Marks blocked tasks and spreads the block to everything ordered after them. Every node is flagged at
// most once (`covered`: its whole subtree is blocked; `spread`: what follows it is marked), so the walk is
// linear even for long sequences.
class Spread {
 public:
  Spread(const Cell& cell, const ExecutionState& state)
      : cell_(cell), state_(state), cause_(cell.nodes.size()), in_htn_(cell.nodes.size(), false),
        covered_(cell.nodes.size(), false), spread_(cell.nodes.size(), false),
        position_(cell.nodes.size(), 0), after_(cell.nodes.size()) {
    for (NodeId id : cell.preorder()) {
      in_htn_[id.index()] = true;
      const auto& children = cell.node(id).children;
      for (std::size_t i = 0; i < children.size(); ++i) position_[children[i].index()] = i;
    }
    for (const Precedence& p : cell.precedences)
      if (known(p.before) && known(p.after)) after_[p.before.index()].push_back(p.after);
  }

  void block(NodeId task, NodeId because) {
    if (!known(task) || cause_[task.index()].valid() || cell_.node(task).kind != NodeKind::atomic) return;
    const TaskStatus status = state_.status(task);
    if (status == TaskStatus::done || status == TaskStatus::running) return;
    cause_[task.index()] = because;
    work_.push_back(task);
  }

  void run() {
    for (std::size_t next = 0; next < work_.size(); ++next) {
      const NodeId task = work_[next];
      const NodeId because = cause_[task.index()];
      for (NodeId later : after_[task.index()]) block(later, because);
      for (NodeId at = task; at.valid() && !spread_[at.index()]; at = cell_.node(at).parent) {
        spread_[at.index()] = true;
        const NodeId parent = cell_.node(at).parent;
        if (!parent.valid() || cell_.node(parent).kind != NodeKind::sequential) continue;
        const auto& siblings = cell_.node(parent).children;
        for (std::size_t i = position_[at.index()] + 1; i < siblings.size() && !covered_[siblings[i].index()]; ++i)
          cover(siblings[i], because);
      }
    }
  }

  [[nodiscard]] NodeId cause(NodeId task) const { return cause_[task.index()]; }

 private:
  bool known(NodeId id) const { return id.valid() && id.index() < cell_.nodes.size() && in_htn_[id.index()]; }

  // Blocks every task of a subtree; a covered subtree's later siblings are covered by whoever covered it.
  void cover(NodeId top, NodeId because) {
    std::vector<NodeId> stack{top};
    while (!stack.empty()) {
      const NodeId id = stack.back();
      stack.pop_back();
      if (covered_[id.index()]) continue;
      covered_[id.index()] = true;
      block(id, because);
      for (NodeId child : cell_.node(id).children) stack.push_back(child);
    }
  }

  const Cell& cell_;
  const ExecutionState& state_;
  std::vector<NodeId> cause_;  // per task: the task whose agents are gone (itself, for the first ones)
  std::vector<bool> in_htn_;
  std::vector<bool> covered_;
  std::vector<bool> spread_;
  std::vector<std::size_t> position_;    // index among the parent's children
  std::vector<std::vector<NodeId>> after_;  // extra precedences, by their `before` task
  std::vector<NodeId> work_;
};

}  // namespace

std::vector<bool> away_for_good(const Cell& cell, const ExecutionState& state) {
  std::vector<bool> gone(cell.agents.size(), false);
  for (const Unavailability& window : state.unavailable)
    if (!window.until && window.agent.valid() && window.agent.index() < cell.agents.size())
      gone[window.agent.index()] = true;
  return gone;
}

std::vector<BlockedTask> blocked_tasks(const Cell& cell, const ExecutionState& state) {
  const std::vector<bool> gone = away_for_good(cell, state);
  auto usable = [&](const Capability& c) {
    return c.duration && c.agent.valid() && c.agent.index() < cell.agents.size();
  };

  const std::vector<NodeId> tasks = cell.atomic_tasks();
  Spread spread(cell, state);
  for (NodeId task : tasks) {
    const auto& capabilities = cell.node(task).capabilities;
    bool any = false;
    bool all_gone = true;
    for (const Capability& c : capabilities)
      if (usable(c)) {
        any = true;
        all_gone = all_gone && gone[c.agent.index()];
      }
    if (any && all_gone) spread.block(task, task);
  }
  spread.run();

  std::vector<BlockedTask> out;
  for (NodeId task : tasks) {
    const NodeId because = spread.cause(task);
    if (!because.valid()) continue;
    if (because != task) {
      out.push_back({task, "must follow blocked task " + cell.path(because)});
      continue;
    }
    std::string agents;
    for (const Capability& c : cell.node(task).capabilities)
      if (c.agent.valid() && c.agent.index() < cell.agents.size())
        agents += (agents.empty() ? "" : ", ") + cell.agent(c.agent).name;
    out.push_back({task, "every capable agent (" + agents + ") is unavailable with no return time"});
  }
  return out;
}

}  // namespace mend::model
