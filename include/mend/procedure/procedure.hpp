#pragma once
// A contingency handling procedure (the paper's alpha; docs/procedures.md): a named, ordered list of HTN
// edits plus the contingency it answers. Plain data; the three surface syntaxes (code, tree, ops) parse into it and
// print from it. Every operation keeps the place it was written so validation can point back at it.
#include <mend/model/contingency.hpp>
#include <mend/model/diagnostic.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace mend::procedure {

// The parent of an added node: a node name, or the placeholder `planning_node` for the planning node (the node
// the procedure attaches to, docs/procedures.md; the caller decides which node that is).
struct NodeRef {
  std::string name;
  bool planning_node = false;
  bool operator==(const NodeRef&) const = default;
  [[nodiscard]] std::string str() const { return planning_node ? "planning_node" : name; }
};

// Types are kept as written (`type`, `state`) so validation can say what is wrong and suggest the fix.
struct AddNode {
  NodeRef parent;
  std::string id;
  std::string type;
  std::optional<std::string> agent;
  std::optional<double> duration;
  std::optional<long long> position;  // 0-based among the parent's children; empty = last
  bool operator==(const AddNode&) const = default;
};

struct AddAgentModel {
  std::string task;
  std::string agent;
  std::optional<double> duration;  // required by validation; empty when a tree's agent list gave none
  bool operator==(const AddAgentModel&) const = default;
};

struct SetAgentState {
  std::string agent;
  std::string state;             // "available" | "unavailable"
  std::optional<double> until;   // unavailable only: expected return time (cell clock, seconds)
  bool operator==(const SetAgentState&) const = default;
};

using OperationKind = std::variant<AddNode, AddAgentModel, SetAgentState>;

struct Operation {
  OperationKind op;
  model::SourceMark mark;  // where it was written (not part of equality)
  bool operator==(const Operation& other) const { return op == other.op; }
  [[nodiscard]] std::string_view method() const;  // "add_node", ...
};

struct Procedure {
  std::string name;  // an identifier: [A-Za-z_][A-Za-z0-9_]*
  model::Contingency contingency;
  std::vector<Operation> operations;
  model::SourceMark mark;  // not part of equality
  bool operator==(const Procedure& other) const {
    return name == other.name && contingency == other.contingency && operations == other.operations;
  }
};

// True when `name` can be a procedure name in every syntax (the code syntax needs a Python identifier).
[[nodiscard]] bool is_identifier(std::string_view name);

}  // namespace mend::procedure
