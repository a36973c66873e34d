#include <mend/schedule/schedule.hpp>

#include <algorithm>

namespace mend::schedule {

std::string_view to_string(Status status) {
  switch (status) {
    case Status::optimal: return "optimal";
    case Status::feasible: return "feasible";
    case Status::infeasible: return "infeasible";
    case Status::none: return "none";
  }
  return "none";
}

std::vector<std::vector<std::size_t>> Schedule::by_agent(std::size_t agent_count) const {
  std::vector<std::vector<std::size_t>> lists(agent_count);
  for (std::size_t i = 0; i < assignments.size(); ++i) {
    const auto agent = assignments[i].agent;
    if (agent.valid() && agent.index() < agent_count) lists[agent.index()].push_back(i);
  }
  for (auto& list : lists)
    std::stable_sort(list.begin(), list.end(),
                     [&](std::size_t a, std::size_t b) { return assignments[a].start < assignments[b].start; });
  return lists;
}

}  // namespace mend::schedule
