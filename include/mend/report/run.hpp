#pragma once
// The JSON of what running plans gives: the makespan spread under sampled durations, and the robust choice
// (`mend schedule --robust`, `mend eval`).
#include <mend/execute/executor.hpp>
#include <mend/execute/robust.hpp>
#include <mend/report/json.hpp>

#include <cstddef>

namespace mend::report {

// A duration spread, one shape everywhere: {samples, mean, min, p90, max}.
[[nodiscard]] Json spread(const execute::Distribution& spread);

// {samples, candidates, nominal: plan, chosen: plan}, each plan {planned_on, makespan, spread}.
[[nodiscard]] Json robust(const execute::RobustChoice& choice, std::size_t samples);

}  // namespace mend::report
