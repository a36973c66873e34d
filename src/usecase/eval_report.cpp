#include <mend/usecase/eval_report.hpp>

#include <mend/model/number.hpp>
#include <mend/procedure/syntax.hpp>
#include <mend/viz/charts.hpp>
#include <mend/viz/report.hpp>

namespace mend::usecase {
namespace {

using evaluate::categories;
using model::Category;
using model::format_number;
using Figures = std::map<Category, evaluate::CategoryFigures>;

double share(std::size_t part, std::size_t whole) {
  return 100.0 * static_cast<double>(part) / static_cast<double>(whole);
}

viz::ReportSection success_section(const evaluate::Evaluation& e, const evaluate::Summary& s) {
  const Figures& f = s.figures;
  viz::ReportSection success{.heading = "Success per category (paper Fig. 9)"};
  success.table = s.success;
  viz::BarChart bars{.title = "accepted, and each generator's own candidates accepted", .unit = "%"};
  std::vector<double> accepted;
  for (Category c : categories)
    if (f.contains(c)) {
      bars.groups.emplace_back(model::to_string(c));
      accepted.push_back(share(f.at(c).successes, f.at(c).scenarios));
    }
  bars.series.push_back({"accepted (any route)", accepted, {}});
  for (const auto& label : e.scored) {
    std::vector<double> v;
    for (Category c : categories)
      if (f.contains(c))
        v.push_back(share(f.at(c).scored.contains(label) ? f.at(c).scored.at(label) : 0, f.at(c).scenarios));
    bars.series.push_back({label + " alone", v, {}});
  }
  success.figures.push_back(viz::bar_chart_svg(bars));
  return success;
}

viz::ReportSection t_gen_section(const evaluate::Summary& s, const evaluate::HumanModel& human) {
  viz::ReportSection gen{.heading = "t_gen, the time until an accepted procedure exists (paper Table I)"};
  gen.facts.push_back(s.human_model);
  gen.table = s.t_gen;
  viz::BarChart bars{.title = "t_gen as a share of the nominal makespan t", .unit = "% of t"};
  std::vector<viz::BarSeries> series(4);
  series[0].name = "mend";
  series[1].name = "human model";
  series[2].name = "paper: LLM";
  series[3].name = "paper: human";
  auto add = [&](viz::BarSeries& to, double mean, double sd) {
    to.values.push_back(100 * mean);
    to.deviations.push_back(100 * sd);
  };
  for (Category c : categories) {
    if (!s.figures.contains(c)) continue;
    bars.groups.emplace_back(model::to_string(c));
    const auto& x = s.figures.at(c);
    add(series[0], x.t_gen.mean, x.t_gen.sd);
    add(series[1], x.t_gen_human.mean, x.t_gen_human.sd);
    add(series[2], evaluate::paper_llm_t_gen().at(c).first, evaluate::paper_llm_t_gen().at(c).second);
    add(series[3], human.programming.at(c).first, human.programming.at(c).second);
  }
  bars.series = series;
  gen.figures.push_back(viz::bar_chart_svg(bars));
  return gen;
}

viz::ReportSection makespan_section(const evaluate::Evaluation& e, const evaluate::Summary& s) {
  viz::ReportSection made{.heading = "t', the new makespan (paper Fig. 10)"};
  made.facts.push_back("nominal makespan t = " + format_number(e.nominal, 1) +
                       " s; both recover with the same procedure, mend after its t_gen, the human after its "
                       "availability delay and programming time");
  made.table = s.makespan;
  viz::BarChart bars{.title = "t' per category, mean ± sd", .unit = "s"};
  std::vector<viz::BarSeries> series(2);
  series[0].name = "mend";
  series[1].name = "human-programmed";
  for (Category c : categories) {
    if (!s.figures.contains(c)) continue;
    bars.groups.emplace_back(model::to_string(c));
    const auto& x = s.figures.at(c);
    series[0].values.push_back(x.makespan.mean), series[0].deviations.push_back(x.makespan.sd);
    series[1].values.push_back(x.makespan_human.mean), series[1].deviations.push_back(x.makespan_human.sd);
  }
  bars.series = series;
  made.figures.push_back(viz::bar_chart_svg(bars));
  return made;
}

viz::ReportSection spread_section(const evaluate::Evaluation& e, std::size_t samples) {
  viz::ReportSection spread{.heading = "Robustness: each plan's makespan under sampled durations"};
  spread.facts.push_back(std::to_string(samples) +
                         " runs per plan, each task's duration drawn from its model, the plan's allocation and "
                         "order kept");
  std::vector<viz::SpreadRow> rows{{"nominal plan", e.nominal_spread.min, e.nominal_spread.mean, e.nominal_spread.p90,
                                    e.nominal_spread.max, e.nominal}};
  for (const auto& o : e.outcomes)
    if (o.handled && o.spread.samples > 0)
      rows.push_back({o.name, o.spread.min, o.spread.mean, o.spread.p90, o.spread.max,
                      o.handled->after.schedule.makespan});
  spread.figures.push_back(viz::spread_chart_svg("makespan spread of the nominal plan and each recovered plan", rows));
  return spread;
}

viz::ReportSection case_section(const evaluate::Evaluation& e, const evaluate::Summary& s) {
  viz::ReportSection study{.heading = "Case study: " + e.case_study};
  study.table = s.case_table;
  if (const auto* o = evaluate::case_study(e); o && o->handled) {
    const execute::HandledContingency& h = *o->handled;
    study.code = procedure::print_code(h.procedures);
    study.charts.push_back({"the plan before", &h.before.cell, &h.before.schedule, &h.before.state});
    study.charts.push_back({"the plan after", &h.after.cell, &h.after.schedule, &h.after.state});
  }
  return study;
}

viz::ReportSection scenario_section(const evaluate::ScenarioOutcome& o) {
  viz::ReportSection s{.heading = std::string(model::to_string(o.category)) + ": " + o.name};
  s.facts.push_back(std::string(o.success() ? "accepted" : "NOT accepted") + " (" +
                    std::string(evaluate::route_name(o)) + "); " + o.origin);
  for (const auto& finding : o.findings) s.facts.push_back("finding: " + finding);
  for (const auto& [label, a] : o.scored)
    s.facts.push_back(label + " alone: " + (a.success ? "accepted" : "rejected: " + a.why));
  if (!o.handled) return s;
  s.facts.push_back("t_gen " + format_number(o.t_gen, 1) + " s (human model " + format_number(o.t_gen_human, 1) +
                    " s after waiting " + format_number(o.t_wait_human, 1) + " s); t' " + format_number(o.makespan, 1) +
                    " s (human " + format_number(o.makespan_human, 1) + " s); " + std::to_string(o.undo) + " undo, " +
                    std::to_string(o.redo) + " redo, " + std::to_string(o.recovery) + " recovery tasks");
  const execute::HandledContingency& h = *o.handled;
  s.code = procedure::print_code(h.procedures);
  s.charts.push_back({"before", &h.before.cell, &h.before.schedule, &h.before.state});
  s.charts.push_back({"after", &h.after.cell, &h.after.schedule, &h.after.state});
  return s;
}

}  // namespace

std::string evaluation_page(const evaluate::Evaluation& e, const evaluate::Summary& summary,
                            const evaluate::EvalOptions& options) {
  viz::RunReport page;
  page.title = "mend eval: " + e.suite;
  page.summary = summary.notes;
  page.sections.push_back(success_section(e, summary));
  page.sections.push_back(t_gen_section(summary, options.human));
  page.sections.push_back(makespan_section(e, summary));
  if (options.samples > 0) page.sections.push_back(spread_section(e, options.samples));
  page.sections.push_back(case_section(e, summary));
  for (const auto& o : e.outcomes) page.sections.push_back(scenario_section(o));
  return viz::report_html(page);
}

}  // namespace mend::usecase
