#pragma once
// The cell: agents, parts, the HTN and the task model, as plain data with typed ids.
// The model does not enforce validity (duplicate names, missing durations are representable)
// so that loaders can report every problem at once; model::validate() checks a cell.
#include <mend/model/diagnostic.hpp>
#include <mend/model/ids.hpp>

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace mend::model {

enum class AgentKind { human, robot, mobile };
enum class AgentState { available, unavailable };
enum class PartState { ok, missing, defective };
enum class NodeKind { sequential, parallel, independent, atomic };

[[nodiscard]] std::string_view to_string(AgentKind);
[[nodiscard]] std::string_view to_string(AgentState);
[[nodiscard]] std::string_view to_string(PartState);
[[nodiscard]] std::string_view to_string(NodeKind);
[[nodiscard]] std::optional<AgentKind> parse_agent_kind(std::string_view);
[[nodiscard]] std::optional<AgentState> parse_agent_state(std::string_view);
[[nodiscard]] std::optional<PartState> parse_part_state(std::string_view);
[[nodiscard]] std::optional<NodeKind> parse_node_kind(std::string_view);

struct Agent {
  std::string name;
  AgentKind kind = AgentKind::robot;
  std::optional<std::string> station;
  AgentState state = AgentState::available;
  SourceMark mark;
};

struct Part {
  std::string name;
  PartState state = PartState::ok;
  std::string description;
  SourceMark mark;
};

// A task duration in seconds. The planner uses mean(); the simulator samples.
struct Duration {
  enum class Kind { deterministic, uniform, normal, lognormal };
  Kind kind = Kind::deterministic;
  // deterministic: a = value; uniform: [a, b]; normal and lognormal: a = mean, b = standard deviation
  // (of the duration itself, in seconds, not of its logarithm).
  double a = 0;
  double b = 0;

  [[nodiscard]] static Duration fixed(double seconds) { return {Kind::deterministic, seconds, 0}; }
  [[nodiscard]] double mean() const;
  [[nodiscard]] double standard_deviation() const;  // 0 for a deterministic duration
  [[nodiscard]] bool operator==(const Duration&) const = default;
};
[[nodiscard]] std::string_view to_string(Duration::Kind);
[[nodiscard]] std::optional<Duration::Kind> parse_duration_kind(std::string_view);

// One agent able to do an atomic task; duration empty when the source did not give one.
struct Capability {
  AgentId agent;
  std::optional<Duration> duration;
  SourceMark mark;
};

struct Node {
  std::string name;  // the id users write
  NodeKind kind = NodeKind::atomic;
  std::vector<NodeId> children;  // ordered
  NodeId parent;                 // invalid for the root
  std::vector<Capability> capabilities;  // atomic only: the task model
  std::vector<PartId> parts;             // parts this task installs or works on (optional)
  SourceMark mark;

  // The shortest mean duration over the capable agents; empty when none has a duration.
  [[nodiscard]] std::optional<double> fastest_duration() const;
};

// Station layout: named places where agents work; one may be the contingency (disassembly) cell.
struct Station {
  std::string name;
  bool contingency = false;
  SourceMark mark;
};

// How completed work is undone when a repair needs access (used by the contingency manager).
struct DisassemblyRules {
  std::vector<std::pair<std::string, std::string>> inverse_verbs;  // e.g. {"insert", "remove"}
  std::optional<AgentId> agent;      // who disassembles (e.g. the contingency cell's human)
  double duration_factor = 1.0;      // disassembly time = factor * assembly time
  std::optional<std::string> scope;  // "subassembly" (default) or a node name bounding the search
  // To reach `part`, the parts in `covered_by` must be removed first (e.g. engine covered by the upper cover).
  struct Access {
    PartId part;
    std::vector<PartId> covered_by;
    bool operator==(const Access&) const = default;
  };
  std::vector<Access> access;
  std::optional<double> transfer_duration;  // mobile platform's trip to or from the contingency cell, seconds
};

// An ordering the HTN alone does not imply: `before` ends before `after` starts (both atomic).
// Used for the authors' multi-product convention (product k before product k+1 per sub-task).
struct Precedence {
  NodeId before;
  NodeId after;
  bool operator==(const Precedence&) const = default;
};

struct Cell {
  std::string name;
  std::vector<Agent> agents;
  std::vector<Part> parts;
  std::vector<Node> nodes;
  NodeId root;
  std::vector<Station> stations;
  std::optional<DisassemblyRules> disassembly;
  std::vector<Precedence> precedences;

  [[nodiscard]] const Node& node(NodeId id) const { return nodes.at(id.index()); }
  [[nodiscard]] Node& node(NodeId id) { return nodes.at(id.index()); }
  [[nodiscard]] const Agent& agent(AgentId id) const { return agents.at(id.index()); }
  [[nodiscard]] Agent& agent(AgentId id) { return agents.at(id.index()); }
  [[nodiscard]] const Part& part(PartId id) const { return parts.at(id.index()); }

  // Name lookups (first match when names repeat; validate() reports repeats).
  [[nodiscard]] std::optional<NodeId> find_node(std::string_view name) const;
  [[nodiscard]] std::optional<AgentId> find_agent(std::string_view name) const;
  [[nodiscard]] std::optional<PartId> find_part(std::string_view name) const;
  // Call after adding or renaming agents, parts or nodes.
  void reindex();

  // Builders that keep parent/child links consistent; position = index among siblings (default: last).
  NodeId add_node(std::string name, NodeKind kind, NodeId parent, std::optional<std::size_t> position = {});
  AgentId add_agent(Agent agent);
  PartId add_part(Part part);

  // "root/child/grandchild" by names.
  [[nodiscard]] std::string path(NodeId id) const;
  // Atomic tasks under a node (the node itself if atomic), in HTN order.
  [[nodiscard]] std::vector<NodeId> atomic_tasks(NodeId under) const;
  [[nodiscard]] std::vector<NodeId> atomic_tasks() const { return atomic_tasks(root); }
  // Nodes reachable from the root in depth-first pre-order.
  [[nodiscard]] std::vector<NodeId> preorder() const;
  [[nodiscard]] const Capability* capability(NodeId task, AgentId agent) const;

  // HTN queries. Parent chains end at the root (or after nodes.size() steps on hand-made data with a cycle).
  // The ancestors of a node, its parent first and the root last.
  [[nodiscard]] std::vector<NodeId> ancestors(NodeId id) const;
  // True when `node` is `ancestor` or lies in its subtree.
  [[nodiscard]] bool is_under(NodeId node, NodeId ancestor) const;
  // The deepest node every one of `nodes` is under; invalid when the list is empty or spans two trees.
  [[nodiscard]] NodeId lowest_common_ancestor(std::span<const NodeId> nodes) const;
  // True when the HTN orders a before b: their lowest common ancestor is sequential and holds a in an earlier
  // child than b. A node neither precedes nor follows its own ancestors.
  [[nodiscard]] bool precedes(NodeId a, NodeId b) const;

 private:
  std::unordered_map<std::string, NodeId> node_index_;
  std::unordered_map<std::string, AgentId> agent_index_;
  std::unordered_map<std::string, PartId> part_index_;
};

}  // namespace mend::model
