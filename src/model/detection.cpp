#include <mend/model/detection.hpp>

namespace mend::model {

std::vector<NodeId> stop_failed_work(const Cell& cell, ExecutionState& state, const Contingency& contingency) {
  std::vector<NodeId> stopped;
  const auto failed = cell.find_node(contingency.failed);
  if (!failed) return stopped;
  for (NodeId task : cell.atomic_tasks(*failed)) {
    auto it = state.tasks.find(task);
    if (it == state.tasks.end() || it->second.status != TaskStatus::running) continue;
    it->second.status = TaskStatus::failed;
    it->second.end = state.now;
    stopped.push_back(task);
  }
  return stopped;
}

}  // namespace mend::model
