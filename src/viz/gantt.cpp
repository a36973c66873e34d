#include <mend/viz/gantt.hpp>

#include "html_escape.hpp"

#include <mend/model/number.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

namespace mend::viz {
namespace {

using model::NodeId;

using detail::esc;

using model::format_number;

// SVG coordinates: a tenth of a pixel is finer than any screen shows.
std::string px(double v) { return format_number(v, 1); }

// Colour-blind-friendly palette; a task's colour is that of its top-level subtree (child of the root).
constexpr std::array<const char*, 12> palette{"#4e79a7", "#f28e2b", "#59a14f", "#e15759", "#76b7b2", "#edc948",
                                              "#b07aa1", "#ff9da7", "#9c755f", "#8cd17d", "#86bcb6", "#d4a6c8"};

// Keeps a label inside its bar. Ids often share a long prefix ("stationB_..."), so leading words are dropped
// first ("\u2026place_wheel"), then the end is cut; the full id is in the bar's tooltip.
std::string fit(const std::string& label, double width, double char_width) {
  const auto room = static_cast<std::size_t>(std::max(0.0, (width - 6) / char_width));
  if (label.size() <= room) return label;
  if (room < 4) return {};
  std::string rest = label;
  for (auto cut = rest.find('_'); cut != std::string::npos && cut + 1 < rest.size(); cut = rest.find('_')) {
    rest = rest.substr(cut + 1);
    if (rest.size() + 1 <= room) return "\u2026" + rest;
  }
  return "\u2026" + rest.substr(0, room - 2) + "\u2026";
}

// Characters as displayed (UTF-8 continuation bytes do not count).
std::size_t visible_length(const std::string& s) {
  return static_cast<std::size_t>(
      std::count_if(s.begin(), s.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
}

// A tick step of 1, 2 or 5 times a power of ten giving at least min_px between ticks.
double tick_step(double px_per_s, double min_px) {
  double step = std::pow(10.0, std::floor(std::log10(std::max(min_px / px_per_s, 1e-9))));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (step * m * px_per_s >= min_px) return step * m;
  return step * 10;
}

// Colour groups: the subtrees two levels below the root (e.g. one station's assembly), or the root's
// children when the HTN is shallower. Returns each node's group and the groups' nodes.
std::pair<std::vector<std::size_t>, std::vector<NodeId>> groups(const model::Cell& cell) {
  std::vector<std::size_t> group(cell.nodes.size(), 0);
  std::vector<NodeId> heads;
  if (!cell.root.valid()) return {group, heads};
  for (NodeId top : cell.node(cell.root).children) {
    const auto& below = cell.node(top).children;
    if (below.empty() || cell.node(top).kind == model::NodeKind::atomic) {
      heads.push_back(top);
      continue;
    }
    for (NodeId child : below) heads.push_back(child);
  }
  for (std::size_t g = 0; g < heads.size(); ++g)
    for (NodeId task : cell.atomic_tasks(heads[g])) group[task.index()] = g;
  return {group, heads};
}

}  // namespace

std::string gantt_svg(const model::Cell& cell, const schedule::Schedule& s, const GanttOptions& options) {
  const double now = options.state ? options.state->now : 0;
  double horizon = std::max({s.makespan, s.lower_bound, now, 1.0});
  for (const auto& a : s.assignments) horizon = std::max(horizon, a.end);

  // Wide enough that a typical task shows its label; the page scrolls sideways for long schedules.
  std::vector<double> durations;
  for (const auto& a : s.assignments)
    if (a.end > a.start) durations.push_back(a.end - a.start);
  std::sort(durations.begin(), durations.end());
  const double typical = durations.empty() ? horizon : durations[durations.size() / 2];
  const double label_w = 170, right = 210, row_h = 46, top = 34, axis_h = 26;
  const double px_per_s = std::clamp(70.0 / typical, 1100.0 / horizon, 4000.0 / horizon);
  const double plot_w = horizon * px_per_s;
  const double width = label_w + plot_w + right;
  const std::size_t rows = cell.agents.size();
  const double height = top + axis_h + rows * row_h + 10;
  const double char_w = 6.4;  // 11 px sans-serif, average glyph
  auto x = [&](double t) { return label_w + t * px_per_s; };

  const auto [group, heads] = groups(cell);
  const auto lists = s.by_agent(cell.agents.size());

  std::ostringstream svg;
  svg << "<svg xmlns='http://www.w3.org/2000/svg' width='" << px(width) << "' height='" << px(height)
      << "' font-family='DejaVu Sans, Arial, sans-serif' font-size='11'>\n";
  svg << "<defs><pattern id='away' width='8' height='8' patternUnits='userSpaceOnUse' "
         "patternTransform='rotate(45)'><rect width='8' height='8' fill='#eeeeee'/>"
         "<line x1='0' y1='0' x2='0' y2='8' stroke='#bbbbbb' stroke-width='3'/></pattern></defs>\n";
  // Rows with alternating shading and agent names.
  for (std::size_t a = 0; a < rows; ++a) {
    const double y = top + axis_h + a * row_h;
    svg << "<rect x='0' y='" << px(y) << "' width='" << px(width) << "' height='" << px(row_h) << "' fill='"
        << (a % 2 ? "#f7f7f7" : "#ffffff") << "'/>\n";
    const bool idle = lists[a].empty();
    svg << "<text x='8' y='" << px(y + row_h / 2 + 4) << "' font-size='12' fill='" << (idle ? "#999999" : "#222222")
        << "'>" << esc(fit(cell.agents[a].name, label_w - 8, 7.0)) << (idle ? " (idle)" : "")
        << "<title>" << esc(cell.agents[a].name) << "</title></text>\n";
  }
  // Time axis with grid lines.
  const double step = tick_step(px_per_s, 70);
  svg << "<line x1='" << px(label_w) << "' y1='" << px(top + axis_h) << "' x2='" << px(x(horizon)) << "' y2='"
      << px(top + axis_h) << "' stroke='#444444'/>\n";
  for (double t = 0; t <= horizon + 1e-9; t += step) {
    svg << "<line x1='" << px(x(t)) << "' y1='" << px(top + axis_h - 5) << "' x2='" << px(x(t)) << "' y2='"
        << px(height - 10) << "' stroke='#dddddd'/>\n";
    svg << "<text x='" << px(x(t)) << "' y='" << px(top + axis_h - 9) << "' text-anchor='middle' fill='#444444'>"
        << format_number(t) << " s</text>\n";
  }
  // Windows when agents are away.
  if (options.state)
    for (const auto& w : options.state->unavailable) {
      if (!w.agent.valid() || w.agent.index() >= rows) continue;
      const double from = std::max(0.0, w.from), until = std::min(horizon, w.until.value_or(horizon));
      if (until <= from) continue;
      const double y = top + axis_h + w.agent.index() * row_h;
      svg << "<rect x='" << px(x(from)) << "' y='" << px(y + 2) << "' width='" << px((until - from) * px_per_s)
          << "' height='" << px(row_h - 4) << "' fill='url(#away)'><title>" << esc(cell.agents[w.agent.index()].name)
          << " unavailable from " << format_number(w.from) << " s"
          << (w.until ? " until " + format_number(*w.until) + " s" : std::string(", return unknown"))
          << "</title></rect>\n";
    }
  // Task bars: colour by subtree; done work faded, running work outlined. A label goes inside its bar when
  // it fits, else above or below it in a free lane, else only in the tooltip (and the table below).
  const double bar_top = 14, bar_h = 18, small_w = 5.9;
  for (std::size_t a = 0; a < rows; ++a) {
    double lane_end[2] = {-1e9, -1e9};  // right end of the last label above / below the bars
    for (std::size_t i : lists[a]) {
      const auto& as = s.assignments[i];
      const double y = top + axis_h + a * row_h + bar_top;
      const double x0 = x(as.start);
      const double w = std::max(1.5, (as.end - as.start) * px_per_s);
      const auto& node = cell.node(as.task);
      const char* colour = palette[group[as.task.index()] % palette.size()];
      const bool done = as.origin == model::TaskStatus::done;
      const bool running = as.origin == model::TaskStatus::running;
      svg << "<g><title>" << esc(cell.path(as.task)) << "\n"
          << esc(cell.agents[a].name) << ": " << format_number(as.start) << " s \u2013 " << format_number(as.end)
          << " s (" << format_number(as.end - as.start) << " s)" << (done ? ", done" : running ? ", running" : "")
          << "</title>";
      svg << "<rect x='" << px(x0) << "' y='" << px(y) << "' width='" << px(w) << "' height='" << px(bar_h)
          << "' rx='3' fill='" << colour << "' fill-opacity='" << (done ? "0.35" : "0.9") << "' stroke='"
          << (running ? "#000000" : "#ffffff") << "' stroke-width='" << (running ? "1.5" : "1") << "'/>";
      auto text_inside = [&](const std::string& text) {
        svg << "<text x='" << px(x0 + 3) << "' y='" << px(y + bar_h / 2 + 4) << "' fill='"
            << (done ? "#333333" : "#ffffff") << "'>" << esc(text) << "</text>";
      };
      if (node.name.size() * char_w + 6 <= w) {
        text_inside(node.name);
      } else {
        const std::string outside = node.name.size() > 34 ? node.name.substr(0, 33) + "\u2026" : node.name;
        const double text_w = static_cast<double>(outside.size()) * small_w;
        bool placed = false;
        for (int lane = 0; lane < 2 && !placed; ++lane) {
          if (lane_end[lane] + 4 > x0) continue;
          lane_end[lane] = x0 + text_w;
          const double ty = lane == 0 ? y - 3 : y + bar_h + 10;
          svg << "<text x='" << px(x0) << "' y='" << px(ty) << "' font-size='10' fill='#333333'>" << esc(outside)
              << "</text>";
          placed = true;
        }
        // Both lanes taken: a shortened label inside, if enough of it is left to recognise.
        const std::string inside = fit(node.name, w, char_w);
        if (!placed && visible_length(inside) >= 8) text_inside(inside);
      }
      svg << "</g>\n";
    }
  }
  // Now, makespan and bound markers.
  auto marker = [&](double t, const char* colour, const std::string& text, double dy) {
    svg << "<line x1='" << px(x(t)) << "' y1='" << px(top + axis_h) << "' x2='" << px(x(t)) << "' y2='"
        << px(height - 10) << "' stroke='" << colour << "' stroke-width='1.5' stroke-dasharray='5,3'/>\n";
    svg << "<text x='" << px(x(t) + 3) << "' y='" << px(top - 10 + dy) << "' fill='" << colour << "'>" << esc(text)
        << "</text>\n";
  };
  if (now > 0) marker(now, "#d62728", "now " + format_number(now) + " s", 0);
  marker(s.makespan, "#222222", "makespan " + format_number(s.makespan) + " s", 0);
  if (s.lower_bound > 0 && s.lower_bound < s.makespan)
    marker(s.lower_bound, "#1f77b4", "bound " + format_number(s.lower_bound) + " s", 12);
  svg << "</svg>\n";
  return svg.str();
}

std::string gantt_html(const model::Cell& cell, const schedule::Schedule& s, const GanttOptions& options) {
  const std::string title = options.title.empty() ? cell.name : options.title;
  const double now = options.state ? options.state->now : 0;
  const std::size_t rows = cell.agents.size();
  const auto heads = groups(cell).second;
  const auto lists = s.by_agent(cell.agents.size());
  std::ostringstream html;
  const std::string heading = title + " \u2014 makespan " + format_number(s.makespan) + " s, " +
                              (s.lower_bound > 0 ? "bound " + format_number(s.lower_bound) + " s, gap " +
                                                       format_number(100 * s.gap(), 1) + " %, "
                                                 : std::string("no lower bound given, ")) +
                              std::string(schedule::to_string(s.status));
  html << "<!DOCTYPE html>\n<html lang='en'><head><meta charset='utf-8'><title>" << esc(heading) << "</title>\n"
       << "<style>body{font-family:'DejaVu Sans',Arial,sans-serif;margin:16px;color:#222}"
          "h1{font-size:18px;margin:0 0 8px}.chart{overflow-x:auto;border:1px solid #ccc}"
          ".blocked{background:#fff3f3;border:1px solid #e0a0a0;padding:6px 10px;margin:8px 0}"
          ".legend span{display:inline-block;margin:2px 12px 2px 0}.legend i{display:inline-block;width:12px;"
          "height:12px;margin-right:4px;vertical-align:-1px}table{border-collapse:collapse;font-size:12px;"
          "margin-top:12px}td,th{border:1px solid #ddd;padding:3px 6px;text-align:left;vertical-align:top}"
          "</style></head><body>\n";
  html << "<h1>" << esc(heading) << "</h1>\n";
  html << "<div>" << s.assignments.size() << " tasks on " << rows << " agents";
  if (now > 0) html << "; planned from now = " << format_number(now) << " s";
  html << ". Hover a bar for the task's full id and times.</div>\n";
  if (!s.blocked.empty()) {
    html << "<div class='blocked'><b>" << s.blocked.size() << " blocked task(s)</b>, not scheduled:<ul>\n";
    for (const auto& b : s.blocked)
      html << "<li>" << esc(cell.path(b.task)) << ": " << esc(b.reason) << "</li>\n";
    html << "</ul></div>\n";
  }
  if (cell.root.valid()) {
    html << "<div class='legend'>";
    for (std::size_t g = 0; g < heads.size() && g < 60; ++g)
      html << "<span><i style='background:" << palette[g % palette.size()] << "'></i>"
           << esc(cell.node(heads[g]).name) << "</span>";
    html << "</div>\n";
  }
  html << "<div class='chart'>\n" << gantt_svg(cell, s, options) << "</div>\n";
  html << "<table><tr><th>agent</th><th>tasks in order (start\u2013end, s)</th></tr>\n";
  for (std::size_t a = 0; a < rows; ++a) {
    if (lists[a].empty()) continue;
    html << "<tr><td>" << esc(cell.agents[a].name) << "</td><td>";
    bool first = true;
    for (std::size_t i : lists[a]) {
      const auto& as = s.assignments[i];
      html << (first ? "" : " \u2192 ") << esc(cell.node(as.task).name) << " (" << format_number(as.start) << "\u2013"
           << format_number(as.end) << ")";
      first = false;
    }
    html << "</td></tr>\n";
  }
  html << "</table>\n</body></html>\n";
  return html.str();
}

}  // namespace mend::viz
