#pragma once
// Moments of a schedule for re-planning scenarios (tests, benchmarks): pair with state_at()
// (snapshot.hpp) to get the execution state there.
#include <mend/schedule/schedule.hpp>
#include <mend/schedule/snapshot.hpp>

#include <cstddef>
#include <optional>

namespace mend::schedule {

// The earliest moment at which at least `done` tasks are done and exactly `running` are running
// (looked for at start and end times and half-way between them); empty when there is none.
[[nodiscard]] std::optional<double> moment_with(const Schedule& schedule, std::size_t done, std::size_t running);

}  // namespace mend::schedule
