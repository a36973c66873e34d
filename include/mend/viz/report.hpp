#pragma once
// A run's report as one self-contained HTML page (docs/run.md): a summary, then one section per contingency
// with its facts, the procedure's code and structural diff, and Gantt charts of the plan before and after.
// Plain data in, so the page needs nothing but the model and the schedules; no scripts, no external files.
#include <mend/model/cell.hpp>
#include <mend/model/state.hpp>
#include <mend/schedule/schedule.hpp>

#include <string>
#include <vector>

namespace mend::viz {

struct ReportChart {
  std::string caption;
  const model::Cell* cell = nullptr;
  const schedule::Schedule* schedule = nullptr;
  const model::ExecutionState* state = nullptr;  // draws now and the agents' time away; may be null
};

struct ReportSection {
  std::string heading;
  std::vector<std::string> facts;  // one line each
  std::string code;                // shown as written (a procedure), may be empty
  std::vector<std::string> diff;   // one line each
  std::vector<std::vector<std::string>> table;  // rows of cells, the first the header; may be empty
  std::vector<std::string> figures;  // ready SVG (charts.hpp), shown before the Gantt charts
  std::vector<ReportChart> charts;
};

struct RunReport {
  std::string title;
  std::vector<std::string> summary;  // one line each
  std::vector<ReportSection> sections;
};

[[nodiscard]] std::string report_html(const RunReport& report);

}  // namespace mend::viz
