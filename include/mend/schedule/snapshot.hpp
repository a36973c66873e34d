#pragma once
// The execution state a schedule implies at a moment: what has finished, what is under way.
// Used to start a re-plan "from the tasks the plan has done by now" (contingency scenarios, the executor).
#include <mend/model/state.hpp>
#include <mend/schedule/schedule.hpp>

namespace mend::schedule {

// Tasks ending at or before `now` are done, tasks started before `now` and ending after are running,
// the rest pending; agent unavailability is not part of a schedule and stays empty.
[[nodiscard]] model::ExecutionState state_at(const Schedule& schedule, double now);

}  // namespace mend::schedule
