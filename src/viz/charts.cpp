#include <mend/viz/charts.hpp>

#include "html_escape.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace mend::viz {
namespace {

using detail::esc;

constexpr const char* palette[] = {"#4e79a7", "#f28e2b", "#59a14f", "#e15759", "#76b7b2", "#b07aa1"};

std::string number(double v) {
  std::ostringstream s;
  s.precision(v >= 100 ? 0 : v >= 10 ? 1 : 2);
  s << std::fixed << v;
  return s.str();
}

// A round step for about `ticks` grid lines up to `top`.
double tick_step(double top, int ticks) {
  const double raw = top / ticks;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (raw <= m * magnitude) return m * magnitude;
  return 10 * magnitude;
}

}  // namespace

std::string bar_chart_svg(const BarChart& c) {
  const double left = 56, top = 34, plot_h = 200, group_w = std::max<double>(70, 28.0 * c.series.size() + 24);
  const double width = left + group_w * static_cast<double>(c.groups.size()) + 20, height = top + plot_h + 62;
  double high = 0;
  for (const auto& s : c.series)
    for (std::size_t g = 0; g < s.values.size(); ++g)
      high = std::max(high, s.values[g] + (g < s.deviations.size() && s.deviations[g] ? *s.deviations[g] : 0));
  if (high <= 0) high = 1;
  const double step = tick_step(high, 5);
  high = std::ceil(high / step) * step;
  auto y = [&](double v) { return top + plot_h - plot_h * v / high; };
  std::ostringstream svg;
  svg << "<svg xmlns='http://www.w3.org/2000/svg' width='" << width << "' height='" << height
      << "' font-family='DejaVu Sans,Arial,sans-serif' font-size='11'>\n";
  svg << "<text x='" << left << "' y='16' font-size='13' font-weight='bold'>" << esc(c.title) << "</text>\n";
  for (double v = 0; v <= high + 1e-9; v += step)
    svg << "<line x1='" << left << "' x2='" << width - 10 << "' y1='" << y(v) << "' y2='" << y(v)
        << "' stroke='#ddd'/><text x='" << left - 6 << "' y='" << y(v) + 4 << "' text-anchor='end'>" << number(v)
        << "</text>\n";
  svg << "<text x='12' y='" << top + plot_h / 2 << "' transform='rotate(-90 12 " << top + plot_h / 2
      << ")' text-anchor='middle'>" << esc(c.unit) << "</text>\n";
  const double bar_w = (group_w - 24) / static_cast<double>(std::max<std::size_t>(1, c.series.size()));
  for (std::size_t g = 0; g < c.groups.size(); ++g) {
    const double x0 = left + group_w * static_cast<double>(g) + 12;
    for (std::size_t s = 0; s < c.series.size(); ++s) {
      if (g >= c.series[s].values.size()) continue;
      const double v = c.series[s].values[g], x = x0 + bar_w * static_cast<double>(s);
      svg << "<rect x='" << x << "' y='" << y(v) << "' width='" << bar_w - 3 << "' height='" << y(0) - y(v)
          << "' fill='" << palette[s % 6] << "'><title>" << esc(c.series[s].name + ", " + c.groups[g] + ": " + number(v) + " " + c.unit)
          << "</title></rect>\n";
      if (g < c.series[s].deviations.size() && c.series[s].deviations[g]) {
        const double d = *c.series[s].deviations[g], mid = x + (bar_w - 3) / 2;
        svg << "<line x1='" << mid << "' x2='" << mid << "' y1='" << y(std::max(0.0, v - d)) << "' y2='" << y(v + d)
            << "' stroke='#222'/>\n";
      }
      svg << "<text x='" << x + (bar_w - 3) / 2 << "' y='" << y(v) - 3 << "' text-anchor='middle' font-size='9'>"
          << number(v) << "</text>\n";
    }
    svg << "<text x='" << x0 + (group_w - 24) / 2 << "' y='" << top + plot_h + 16 << "' text-anchor='middle'>"
        << esc(c.groups[g]) << "</text>\n";
  }
  double lx = left;
  for (std::size_t s = 0; s < c.series.size(); ++s) {
    svg << "<rect x='" << lx << "' y='" << top + plot_h + 34 << "' width='10' height='10' fill='" << palette[s % 6]
        << "'/><text x='" << lx + 14 << "' y='" << top + plot_h + 43 << "'>" << esc(c.series[s].name) << "</text>\n";
    lx += 24 + 7.0 * static_cast<double>(c.series[s].name.size());
  }
  svg << "</svg>\n";
  return svg.str();
}

std::string spread_chart_svg(const std::string& title, const std::vector<SpreadRow>& rows) {
  const double label_w = 250, left = label_w + 10, plot_w = 560, row_h = 18, top = 40;
  const double width = left + plot_w + 30, height = top + row_h * static_cast<double>(rows.size()) + 40;
  double low = 1e300, high = 0;
  for (const auto& r : rows) {
    low = std::min(low, r.nominal ? std::min(r.min, *r.nominal) : r.min);
    high = std::max(high, r.nominal ? std::max(r.max, *r.nominal) : r.max);
  }
  if (rows.empty()) low = 0, high = 1;
  const double step = tick_step(std::max(1.0, high - low), 6);
  low = std::floor(low / step) * step;
  high = std::ceil(high / step) * step;
  if (high <= low) high = low + step;
  auto x = [&](double v) { return left + plot_w * (v - low) / (high - low); };
  std::ostringstream svg;
  svg << "<svg xmlns='http://www.w3.org/2000/svg' width='" << width << "' height='" << height
      << "' font-family='DejaVu Sans,Arial,sans-serif' font-size='11'>\n";
  svg << "<text x='10' y='16' font-size='13' font-weight='bold'>" << esc(title) << "</text>\n"
      << "<text x='10' y='30' font-size='10' fill='#555'>line: min to max; box: mean to P90; black mark: makespan "
         "with mean durations (s)</text>\n";
  for (double v = low; v <= high + 1e-9; v += step)
    svg << "<line x1='" << x(v) << "' x2='" << x(v) << "' y1='" << top << "' y2='" << height - 24
        << "' stroke='#eee'/><text x='" << x(v) << "' y='" << height - 10 << "' text-anchor='middle'>" << number(v)
        << "</text>\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    const double cy = top + row_h * static_cast<double>(i) + row_h / 2;
    svg << "<text x='" << label_w << "' y='" << cy + 4 << "' text-anchor='end'>" << esc(r.label) << "</text>\n"
        << "<line x1='" << x(r.min) << "' x2='" << x(r.max) << "' y1='" << cy << "' y2='" << cy << "' stroke='#4e79a7'/>\n"
        << "<rect x='" << x(r.mean) << "' y='" << cy - 5 << "' width='" << std::max(1.0, x(r.p90) - x(r.mean))
        << "' height='10' fill='#a0cbe8' stroke='#4e79a7'><title>" << esc(r.label) << ": mean " << number(r.mean)
        << " s, P90 " << number(r.p90) << " s, max " << number(r.max) << " s</title></rect>\n";
    if (r.nominal)
      svg << "<line x1='" << x(*r.nominal) << "' x2='" << x(*r.nominal) << "' y1='" << cy - 7 << "' y2='" << cy + 7
          << "' stroke='#000' stroke-width='2'/>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace mend::viz
