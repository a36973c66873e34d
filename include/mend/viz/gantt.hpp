#pragma once
// A self-contained HTML page with an SVG Gantt chart of a schedule: one row per agent, a time axis,
// makespan / bound / gap / status in the title, blocked tasks listed, and per-agent task lists below.
// No scripts or external resources, so it opens offline in any browser.
#include <mend/model/cell.hpp>
#include <mend/model/state.hpp>
#include <mend/schedule/schedule.hpp>

#include <string>

namespace mend::viz {

struct GanttOptions {
  std::string title;                           // default: the cell's name
  const model::ExecutionState* state = nullptr;  // draws `now` and the agents' unavailability windows
};

[[nodiscard]] std::string gantt_html(const model::Cell& cell, const schedule::Schedule& schedule,
                                     const GanttOptions& options = {});
// The chart alone (an <svg> element), for pages that show several.
[[nodiscard]] std::string gantt_svg(const model::Cell& cell, const schedule::Schedule& schedule,
                                    const GanttOptions& options = {});

}  // namespace mend::viz
