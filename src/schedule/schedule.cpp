#include <mend/schedule/schedule.hpp>
#include <mend/schedule/status.hpp>

#include <algorithm>
#include <array>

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

namespace {
constexpr std::array statuses{Status::optimal, Status::feasible, Status::infeasible, Status::none};
}

std::optional<Status> parse_status(std::string_view text) {
  for (Status s : statuses)
    if (to_string(s) == text) return s;
  return std::nullopt;
}

std::string status_names() {
  std::string out;
  for (Status s : statuses) out += (out.empty() ? "" : ", ") + std::string(to_string(s));
  return out;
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
