#include <mend/viz/gantt.hpp>
#include <mend/viz/report.hpp>

#include "html_escape.hpp"

#include <sstream>

namespace mend::viz {
namespace {

using detail::esc;

void lines(std::ostringstream& html, const std::vector<std::string>& items) {
  if (items.empty()) return;
  html << "<ul>\n";
  for (const auto& i : items) html << "<li>" << esc(i) << "</li>\n";
  html << "</ul>\n";
}

}  // namespace

std::string report_html(const RunReport& r) {
  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html lang='en'><head><meta charset='utf-8'><title>" << esc(r.title) << "</title>\n"
       << "<style>body{font-family:'DejaVu Sans',Arial,sans-serif;margin:16px;color:#222;max-width:100%}"
          "h1{font-size:20px}h2{font-size:16px;margin-top:28px;border-top:1px solid #ccc;padding-top:12px}"
          "h3{font-size:13px;margin:12px 0 4px}.chart{overflow-x:auto;border:1px solid #ccc}"
          "pre{background:#f6f6f6;border:1px solid #ddd;padding:8px;overflow-x:auto;font-size:12px}"
          "ul{margin:4px 0}table{border-collapse:collapse;font-size:12px;margin:6px 0}"
          "th,td{border:1px solid #ccc;padding:3px 6px;text-align:left}th{background:#f0f0f0}</style></head><body>\n";
  html << "<h1>" << esc(r.title) << "</h1>\n";
  lines(html, r.summary);
  for (const auto& s : r.sections) {
    html << "<h2>" << esc(s.heading) << "</h2>\n";
    lines(html, s.facts);
    if (!s.code.empty()) html << "<h3>Procedure</h3>\n<pre>" << esc(s.code) << "</pre>\n";
    if (!s.diff.empty()) {
      html << "<h3>What it changes</h3>\n<pre>";
      for (const auto& d : s.diff) html << esc(d) << "\n";
      html << "</pre>\n";
    }
    if (!s.table.empty()) {
      html << "<table>\n";
      for (std::size_t row = 0; row < s.table.size(); ++row) {
        html << "<tr>";
        for (const auto& cell : s.table[row]) html << (row == 0 ? "<th>" : "<td>") << esc(cell) << (row == 0 ? "</th>" : "</td>");
        html << "</tr>\n";
      }
      html << "</table>\n";
    }
    for (const auto& f : s.figures) html << "<div class='chart'>\n" << f << "</div>\n";
    for (const auto& c : s.charts) {
      if (!c.cell || !c.schedule) continue;
      html << "<h3>" << esc(c.caption) << "</h3>\n<div class='chart'>\n"
           << gantt_svg(*c.cell, *c.schedule, {.title = c.caption, .state = c.state}) << "</div>\n";
    }
  }
  html << "</body></html>\n";
  return html.str();
}

}  // namespace mend::viz
