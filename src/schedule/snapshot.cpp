#include <mend/schedule/snapshot.hpp>

namespace mend::schedule {

model::ExecutionState state_at(const Schedule& schedule, double now) {
  model::ExecutionState state;
  state.now = now;
  for (const Assignment& a : schedule.assignments) {
    if (a.end <= now)
      state.tasks[a.task] = {model::TaskStatus::done, a.agent, a.start, a.end};
    else if (a.start < now)
      state.tasks[a.task] = {model::TaskStatus::running, a.agent, a.start, std::nullopt};
  }
  return state;
}

}  // namespace mend::schedule
