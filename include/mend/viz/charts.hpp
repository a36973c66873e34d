#pragma once
// Small SVG charts for reports (docs/eval.md): grouped bars per category, with an optional error bar per bar,
// and spreads (min, mean, P90, max per row) on one time axis. Self-contained SVG text, no scripts.
#include <optional>
#include <string>
#include <vector>

namespace mend::viz {

struct BarSeries {
  std::string name;
  std::vector<double> values;                     // one per group
  std::vector<std::optional<double>> deviations;  // error bar (plus and minus) per group; may be empty
};

struct BarChart {
  std::string title;
  std::string unit;                 // the value axis, e.g. "%" or "s"
  std::vector<std::string> groups;  // e.g. the categories
  std::vector<BarSeries> series;
};

[[nodiscard]] std::string bar_chart_svg(const BarChart& chart);

struct SpreadRow {
  std::string label;
  double min = 0, mean = 0, p90 = 0, max = 0;
  std::optional<double> nominal;  // the plan's makespan with mean durations, marked when given
};

// One row per plan: a line from min to max, a box from mean to P90, a mark at the nominal makespan.
[[nodiscard]] std::string spread_chart_svg(const std::string& title, const std::vector<SpreadRow>& rows);

}  // namespace mend::viz
