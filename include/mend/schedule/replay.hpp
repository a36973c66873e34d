#pragma once
// Execution states a schedule passes through: for re-planning scenarios in tests, benchmarks and
// simulations (what a cell monitor would report at a given moment if the schedule ran as planned).
#include <mend/model/state.hpp>
#include <mend/schedule/schedule.hpp>

#include <cstddef>
#include <optional>

namespace mend::schedule {

// At `now`: tasks that ended by now are done (with their times), tasks that started before now and
// end after it are running (agent and start), the rest pending.
[[nodiscard]] model::ExecutionState state_at(const Schedule& schedule, double now);

// The earliest moment at which at least `done` tasks are done and exactly `running` are running
// (looked for at start and end times and half-way between them); empty when there is none.
[[nodiscard]] std::optional<double> moment_with(const Schedule& schedule, std::size_t done, std::size_t running);

}  // namespace mend::schedule
