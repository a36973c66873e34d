#pragma once
// The execution state a plan starts from (docs/semantics.md): the current time, what is done or
// running, and when agents are away.
#include <mend/model/ids.hpp>

#include <map>
#include <optional>
#include <string_view>
#include <vector>

namespace mend::model {

enum class TaskStatus { pending, running, done, failed };
[[nodiscard]] std::string_view to_string(TaskStatus);
[[nodiscard]] std::optional<TaskStatus> parse_task_status(std::string_view);

struct TaskProgress {
  TaskStatus status = TaskStatus::pending;
  AgentId agent;                 // done / running / failed: who did it
  std::optional<double> start;   // done / running / failed
  std::optional<double> end;     // done (and failed, when it stopped)
};

// An agent is unavailable over [from, until); until empty = return time unknown.
struct Unavailability {
  AgentId agent;
  double from = 0;
  std::optional<double> until;
};

struct ExecutionState {
  double now = 0;
  std::map<NodeId, TaskProgress> tasks;  // atomic tasks not listed are pending
  std::vector<Unavailability> unavailable;

  [[nodiscard]] TaskStatus status(NodeId task) const {
    auto it = tasks.find(task);
    return it == tasks.end() ? TaskStatus::pending : it->second.status;
  }
};

}  // namespace mend::model
