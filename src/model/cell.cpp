#include <mend/model/cell.hpp>
#include <mend/model/state.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace mend::model {
namespace {

template <class Enum, std::size_t N>
std::optional<Enum> parse_enum(std::string_view text, const std::array<std::string_view, N>& names) {
  for (std::size_t i = 0; i < N; ++i)
    if (names[i] == text) return static_cast<Enum>(i);
  return std::nullopt;
}

constexpr std::array<std::string_view, 3> agent_kind_names{"human", "robot", "mobile"};
constexpr std::array<std::string_view, 2> agent_state_names{"available", "unavailable"};
constexpr std::array<std::string_view, 3> part_state_names{"ok", "missing", "defective"};
constexpr std::array<std::string_view, 4> node_kind_names{"sequential", "parallel", "independent", "atomic"};
constexpr std::array<std::string_view, 4> duration_kind_names{"deterministic", "uniform", "normal", "lognormal"};
constexpr std::array<std::string_view, 4> task_status_names{"pending", "running", "done", "failed"};

}  // namespace

std::string_view to_string(AgentKind v) { return agent_kind_names.at(static_cast<std::size_t>(v)); }
std::string_view to_string(AgentState v) { return agent_state_names.at(static_cast<std::size_t>(v)); }
std::string_view to_string(PartState v) { return part_state_names.at(static_cast<std::size_t>(v)); }
std::string_view to_string(NodeKind v) { return node_kind_names.at(static_cast<std::size_t>(v)); }
std::string_view to_string(Duration::Kind v) { return duration_kind_names.at(static_cast<std::size_t>(v)); }
std::string_view to_string(TaskStatus v) { return task_status_names.at(static_cast<std::size_t>(v)); }
std::optional<AgentKind> parse_agent_kind(std::string_view t) { return parse_enum<AgentKind>(t, agent_kind_names); }
std::optional<AgentState> parse_agent_state(std::string_view t) {
  return parse_enum<AgentState>(t, agent_state_names);
}
std::optional<PartState> parse_part_state(std::string_view t) { return parse_enum<PartState>(t, part_state_names); }
std::optional<NodeKind> parse_node_kind(std::string_view t) { return parse_enum<NodeKind>(t, node_kind_names); }
std::optional<Duration::Kind> parse_duration_kind(std::string_view t) {
  return parse_enum<Duration::Kind>(t, duration_kind_names);
}
std::optional<TaskStatus> parse_task_status(std::string_view t) {
  return parse_enum<TaskStatus>(t, task_status_names);
}

double Duration::mean() const {
  switch (kind) {
    case Kind::uniform: return (a + b) / 2;
    case Kind::deterministic:
    case Kind::normal:
    case Kind::lognormal: return a;
  }
  return a;
}

double Duration::standard_deviation() const {
  switch (kind) {
    case Kind::deterministic: return 0;
    case Kind::uniform: return (b - a) / std::sqrt(12.0);
    case Kind::normal:
    case Kind::lognormal: return b;
  }
  return 0;
}

std::optional<double> Node::fastest_duration() const {
  std::optional<double> best;
  for (const Capability& c : capabilities)
    if (c.duration && (!best || c.duration->mean() < *best)) best = c.duration->mean();
  return best;
}

std::optional<NodeId> Cell::find_node(std::string_view name) const {
  auto it = node_index_.find(std::string(name));
  if (it == node_index_.end()) return std::nullopt;
  return it->second;
}

std::optional<AgentId> Cell::find_agent(std::string_view name) const {
  auto it = agent_index_.find(std::string(name));
  if (it == agent_index_.end()) return std::nullopt;
  return it->second;
}

std::optional<PartId> Cell::find_part(std::string_view name) const {
  auto it = part_index_.find(std::string(name));
  if (it == part_index_.end()) return std::nullopt;
  return it->second;
}

void Cell::reindex() {
  node_index_.clear();
  agent_index_.clear();
  part_index_.clear();
  for (std::size_t i = 0; i < nodes.size(); ++i) node_index_.try_emplace(nodes[i].name, NodeId(i));
  for (std::size_t i = 0; i < agents.size(); ++i) agent_index_.try_emplace(agents[i].name, AgentId(i));
  for (std::size_t i = 0; i < parts.size(); ++i) part_index_.try_emplace(parts[i].name, PartId(i));
}

NodeId Cell::add_node(std::string name, NodeKind kind, NodeId parent, std::optional<std::size_t> position) {
  NodeId id(nodes.size());
  Node node;
  node.name = std::move(name);
  node.kind = kind;
  node.parent = parent;
  node_index_.try_emplace(node.name, id);
  nodes.push_back(std::move(node));
  if (parent.valid()) {
    auto& siblings = nodes.at(parent.index()).children;
    std::size_t at = std::min(position.value_or(siblings.size()), siblings.size());
    siblings.insert(siblings.begin() + static_cast<std::ptrdiff_t>(at), id);
  } else if (!root.valid()) {
    root = id;
  }
  return id;
}

AgentId Cell::add_agent(Agent agent) {
  AgentId id(agents.size());
  agent_index_.try_emplace(agent.name, id);
  agents.push_back(std::move(agent));
  return id;
}

PartId Cell::add_part(Part part) {
  PartId id(parts.size());
  part_index_.try_emplace(part.name, id);
  parts.push_back(std::move(part));
  return id;
}

std::string Cell::path(NodeId id) const {
  std::vector<const std::string*> names;
  for (NodeId at = id; at.valid() && names.size() <= nodes.size(); at = node(at).parent)
    names.push_back(&node(at).name);
  std::string out;
  for (auto it = names.rbegin(); it != names.rend(); ++it) {
    if (!out.empty()) out += '/';
    out += **it;
  }
  return out;
}

std::vector<NodeId> Cell::preorder() const {
  std::vector<NodeId> order;
  if (!root.valid()) return order;
  // Iterative: HTNs from files may be deep; the visited guard stops cycles in hand-made data.
  std::vector<bool> seen(nodes.size(), false);
  std::vector<NodeId> stack{root};
  while (!stack.empty()) {
    NodeId id = stack.back();
    stack.pop_back();
    if (seen.at(id.index())) continue;
    seen[id.index()] = true;
    order.push_back(id);
    const auto& children = node(id).children;
    for (auto it = children.rbegin(); it != children.rend(); ++it) stack.push_back(*it);
  }
  return order;
}

std::vector<NodeId> Cell::atomic_tasks(NodeId under) const {
  std::vector<NodeId> out;
  std::vector<NodeId> stack{under};
  std::vector<bool> seen(nodes.size(), false);
  while (!stack.empty()) {
    NodeId id = stack.back();
    stack.pop_back();
    if (seen.at(id.index())) continue;
    seen[id.index()] = true;
    const Node& n = node(id);
    if (n.kind == NodeKind::atomic) out.push_back(id);
    for (auto it = n.children.rbegin(); it != n.children.rend(); ++it) stack.push_back(*it);
  }
  return out;
}

const Capability* Cell::capability(NodeId task, AgentId agent) const {
  for (const auto& c : node(task).capabilities)
    if (c.agent == agent) return &c;
  return nullptr;
}

std::vector<NodeId> Cell::ancestors(NodeId id) const {
  std::vector<NodeId> chain;
  for (NodeId at = node(id).parent; at.valid() && chain.size() < nodes.size(); at = node(at).parent)
    chain.push_back(at);
  return chain;
}

bool Cell::is_under(NodeId n, NodeId ancestor) const {
  if (n == ancestor) return true;
  const auto chain = ancestors(n);
  return std::find(chain.begin(), chain.end(), ancestor) != chain.end();
}

namespace {
std::vector<NodeId> root_first_chain(const Cell& cell, NodeId id) {
  std::vector<NodeId> chain = cell.ancestors(id);
  std::reverse(chain.begin(), chain.end());
  chain.push_back(id);
  return chain;
}
}  // namespace

NodeId Cell::lowest_common_ancestor(std::span<const NodeId> of) const {
  if (of.empty()) return {};
  std::vector<NodeId> common = root_first_chain(*this, of.front());
  for (NodeId n : of.subspan(1)) {
    const auto chain = root_first_chain(*this, n);
    const auto diverge = std::mismatch(common.begin(), common.end(), chain.begin(), chain.end()).first;
    common.erase(diverge, common.end());
  }
  return common.empty() ? NodeId{} : common.back();
}

bool Cell::precedes(NodeId a, NodeId b) const {
  if (a == b) return false;
  const auto chain_a = root_first_chain(*this, a);
  const auto chain_b = root_first_chain(*this, b);
  const auto [at_a, at_b] = std::mismatch(chain_a.begin(), chain_a.end(), chain_b.begin(), chain_b.end());
  // Different trees (nothing in common) or nested (one chain ends inside the other): no order.
  if (at_a == chain_a.begin() || at_a == chain_a.end() || at_b == chain_b.end()) return false;
  const Node& lca = node(*std::prev(at_a));
  if (lca.kind != NodeKind::sequential) return false;
  auto position = [&](NodeId child) { return std::find(lca.children.begin(), lca.children.end(), child); };
  return position(*at_a) < position(*at_b);
}

}  // namespace mend::model
