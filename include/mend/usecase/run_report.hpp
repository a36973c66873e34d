#pragma once
// What a run session shows (docs/run.md, "What it prints"): the contingencies of a handled event by name, a
// plan's makespan spread as one sentence, and the report page (the makespan story, then per contingency its
// procedure, diff and the plans around it).
#include <mend/usecase/run_session.hpp>

#include <cstdint>
#include <string>

namespace mend::usecase {

// "engine leak + arm_C1 gripper fault".
[[nodiscard]] std::string names_of(const execute::HandledContingency& handled);
// "nominal plan under sampled durations (100 runs): mean 123.4 s, P90 130.0 s, max 140.2 s".
[[nodiscard]] std::string spread_text(const PlanSpread& spread);
// The report page (HTML) of a run of `cell` through `scenario` with `seed`.
[[nodiscard]] std::string run_report_html(const model::Cell& cell, const model::Scenario& scenario,
                                          std::uint64_t seed, const RunOutcome& outcome);

}  // namespace mend::usecase
