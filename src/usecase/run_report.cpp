#include <mend/usecase/run_report.hpp>

#include <mend/model/number.hpp>
#include <mend/procedure/syntax.hpp>
#include <mend/report/text.hpp>
#include <mend/viz/report.hpp>

namespace mend::usecase {
namespace {

using model::format_number;

std::string blocked(const execute::HandledContingency& h) {
  const std::size_t n = h.after.schedule.blocked.size();
  return n == 0 ? std::string() : " (" + std::to_string(n) + " tasks blocked until an agent returns)";
}

std::vector<std::string> summary(const RunOutcome& outcome) {
  const execute::RunResult& r = outcome.result;
  std::vector<std::string> lines{"nominal plan: " + format_number(r.nominal.schedule.makespan, 1) + " s"};
  for (const auto& h : r.handled)
    lines.push_back(names_of(h) + " at " + format_number(h.detected, 1) + " s: the plan went from " +
                    format_number(h.before.schedule.makespan, 1) + " s to " +
                    format_number(h.after.schedule.makespan, 1) + " s" + blocked(h));
  lines.push_back(std::string(r.complete ? "every task done at " : "stopped at ") + format_number(r.makespan, 1) +
                  " s, " + std::to_string(r.tasks_done) + " tasks" + (r.complete ? std::string() : ": " + r.stopped));
  for (const auto& s : outcome.spread) lines.push_back(spread_text(s));
  return lines;
}

viz::ReportSection section(const execute::HandledContingency& h) {
  viz::ReportSection s;
  s.heading = names_of(h) + " at " + format_number(h.detected, 1) + " s";
  for (const auto& c : h.contingencies)
    s.facts.push_back(c.name + ": " + (c.category ? std::string(model::to_string(*c.category)) : "no category") +
                      ", failed " + c.failed + (c.agent.empty() ? "" : ", agent " + c.agent) +
                      (c.part.empty() ? "" : ", part " + c.part) +
                      (c.description.empty() ? "" : " (" + c.description + ")"));
  for (const auto& o : h.origins) s.facts.push_back("procedure: " + o);
  s.facts.push_back("the cell waited " + format_number(h.resumed - h.detected, 1) + " s for it; " +
                    std::to_string(h.undo) + " undo, " + std::to_string(h.redo) + " redo and " +
                    std::to_string(h.recovery) + " recovery tasks");
  s.facts.push_back("plan makespan " + format_number(h.before.schedule.makespan, 1) + " s before, " +
                    format_number(h.after.schedule.makespan, 1) + " s after" + blocked(h));
  s.code = procedure::print_code(h.procedures);
  for (const auto& d : h.diffs)
    for (const auto& line : report::diff_lines(d)) s.diff.push_back(line);
  s.charts.push_back({"the plan before (from " + format_number(h.before.state.now, 1) + " s)", &h.before.cell,
                      &h.before.schedule, &h.before.state});
  s.charts.push_back({"the plan after (from " + format_number(h.resumed, 1) + " s)", &h.after.cell,
                      &h.after.schedule, &h.after.state});
  return s;
}

}  // namespace

std::string names_of(const execute::HandledContingency& h) {
  std::string names;
  for (const auto& c : h.contingencies) names += (names.empty() ? "" : " + ") + c.name;
  return names;
}

std::string spread_text(const PlanSpread& s) {
  const execute::Distribution& d = s.distribution;
  return s.plan + " under sampled durations (" + std::to_string(d.samples) + " runs): mean " +
         format_number(d.mean, 1) + " s, P90 " + format_number(d.p90, 1) + " s, max " + format_number(d.max, 1) + " s";
}

std::string run_report_html(const model::Cell& cell, const model::Scenario& scenario, std::uint64_t seed,
                            const RunOutcome& outcome) {
  viz::RunReport page;
  page.title = cell.name + " run through '" + scenario.name + "' (seed " + std::to_string(seed) + ")";
  page.summary = summary(outcome);
  for (const auto& h : outcome.result.handled) page.sections.push_back(section(h));
  viz::ReportSection end;
  end.heading = "The run as it happened";
  end.charts.push_back({"actual times", &outcome.result.cell, &outcome.as_run, nullptr});
  page.sections.push_back(std::move(end));
  return viz::report_html(page);
}

}  // namespace mend::usecase
