// The pictures of the reports (viz/): the Gantt chart draws one row per agent and one bar per assignment at
// its place on the time axis, marks the current time and the agents' windows away, lists blocked tasks and
// escapes names; the bar chart's bars are as tall as their values; the spread chart has one row per plan.
#include "contingency_fixtures.hpp"

#include <mend/viz/charts.hpp>
#include <mend/viz/gantt.hpp>

#include <gtest/gtest.h>

#include <regex>
#include <string>
#include <vector>

using namespace mend;
using namespace mend::test;

namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

// The numbers of one attribute of every element that starts with `element` (e.g. "<rect x='"), in order.
std::vector<double> attribute(const std::string& svg, const std::string& element, const std::string& name) {
  std::vector<double> out;
  const std::regex tag(element + "[^>]*");
  const std::regex value(" " + name + "='([-0-9.]+)'");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), tag); it != std::sregex_iterator(); ++it) {
    std::smatch m;
    const std::string text = it->str();
    if (std::regex_search(text, m, value)) out.push_back(std::stod(m[1]));
  }
  return out;
}

// Three tasks on two agents: r1 does 0-10 and 10-30, fix_H does 5-15.
schedule::Schedule three_tasks(const Line& l) {
  schedule::Schedule s;
  s.assignments = {{l.insert_engine, l.robot, 0, 10}, {l.pick_cover, l.robot, 10, 30}, {l.wheel, l.human, 5, 15}};
  s.makespan = 30;
  s.lower_bound = 30;
  s.status = schedule::Status::optimal;
  return s;
}

}  // namespace

TEST(VizGantt, DrawsOneBarPerAssignmentWhereItsTimesAre) {
  const Line l = make_line();
  const std::string svg = viz::gantt_svg(l.cell, three_tasks(l));
  for (const char* agent : {"r1", "fix_H", "m1"}) EXPECT_NE(svg.find("<title>" + std::string(agent) + "</title>"), std::string::npos) << agent;
  EXPECT_EQ(count(svg, "<g><title>"), 3u) << "one bar per assignment";
  for (NodeId task : {l.insert_engine, l.pick_cover, l.wheel})
    EXPECT_NE(svg.find("<g><title>" + l.cell.path(task)), std::string::npos) << l.cell.path(task);
  // The bars after the rows' backgrounds: widths in proportion to the durations (10, 20, 10 s).
  const auto widths = attribute(svg, "<g><title>[^<]*</title><rect", "width");
  ASSERT_EQ(widths.size(), 3u) << svg;
  EXPECT_NEAR(widths[1] / widths[0], 2.0, 0.05);
  EXPECT_NEAR(widths[2] / widths[0], 1.0, 0.05);
}

TEST(VizGantt, MarksNowAndTheAgentsAwayWhenGivenAState) {
  const Line l = make_line();
  ExecutionState state;
  state.now = 12;
  state.unavailable.push_back({l.human, 20, 28});
  const std::string without = viz::gantt_svg(l.cell, three_tasks(l));
  const std::string with = viz::gantt_svg(l.cell, three_tasks(l), {.state = &state});
  EXPECT_EQ(count(without, "fill='url(#away)'"), 0u);
  EXPECT_EQ(count(with, "fill='url(#away)'"), 1u) << "fix_H's window away";
  EXPECT_GT(count(with, "<line"), count(without, "<line")) << "a line at now";
}

TEST(VizGantt, ThePageListsBlockedTasksAndEscapesNames) {
  Line l = make_line();
  l.cell.node(l.wheel).name = "wheel <&> 'x'";
  auto s = three_tasks(l);
  s.blocked.push_back({l.f1, "every capable agent is away"});
  const std::string html = viz::gantt_html(l.cell, s, {.title = "plan <1>"});
  EXPECT_NE(html.find("1 blocked task(s)"), std::string::npos);
  EXPECT_NE(html.find("every capable agent is away"), std::string::npos);
  EXPECT_EQ(html.find("plan <1>"), std::string::npos) << "the title is escaped";
  EXPECT_EQ(html.find("wheel <&>"), std::string::npos) << "a task name is escaped";
  EXPECT_NE(html.find("wheel &lt;&amp;&gt;"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos) << "no scripts";
}

TEST(VizCharts, BarsAreAsTallAsTheirValuesWithTheirErrorBars) {
  const viz::BarChart chart{.title = "success",
                            .unit = "%",
                            .groups = {"agent", "task"},
                            .series = {{"mend", {40, 80}, {5.0, std::nullopt}}, {"human", {20, 0}, {}}}};
  const std::string svg = viz::bar_chart_svg(chart);
  // The bars, group by group, come first among the plot's rectangles (the legend's squares are 10 high).
  std::vector<double> heights;
  for (double h : attribute(svg, "<rect x='", "height"))
    if (h != 10) heights.push_back(h);
  ASSERT_EQ(heights.size(), 4u) << svg;
  EXPECT_NEAR(heights[1] / heights[0], 0.5, 0.01) << "20 is half of 40";
  EXPECT_NEAR(heights[2] / heights[0], 2.0, 0.01) << "80 is twice 40";
  EXPECT_NEAR(heights[3], 0, 1e-9);
  EXPECT_EQ(count(svg, "<line x1="), 1u + count(svg, "stroke='#ddd'")) << "one error bar besides the grid lines";
  EXPECT_NE(svg.find(">mend<"), std::string::npos);
  EXPECT_NE(svg.find(">human<"), std::string::npos);
}

TEST(VizCharts, ASpreadChartHasOneRowPerPlanInOrder) {
  const std::string svg = viz::spread_chart_svg(
      "makespans", {{"nominal", 90, 100, 110, 130, 100.0}, {"after <leak>", 200, 230, 260, 300, std::nullopt}});
  EXPECT_NE(svg.find(">nominal<"), std::string::npos);
  EXPECT_NE(svg.find("after &lt;leak&gt;"), std::string::npos);
  EXPECT_LT(svg.find(">nominal<"), svg.find("after &lt;leak&gt;"));
  // Each row's box runs from its mean to its P90: the second is longer (30 s against 10 s).
  const auto widths = attribute(svg, "<rect x='", "width");
  ASSERT_EQ(widths.size(), 2u) << svg;
  EXPECT_NEAR(widths[1] / widths[0], 3.0, 0.05);
}
