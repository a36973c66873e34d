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
using Figures = evaluate::SplitFigures;

// The categories a split has, and each one's figures.
std::vector<std::pair<Category, const evaluate::GroupFigures*>> present(const Figures& f) {
  std::vector<std::pair<Category, const evaluate::GroupFigures*>> out;
  for (Category c : categories)
    if (f.categories.contains(c)) out.emplace_back(c, &f.categories.at(c));
  return out;
}

// A bar's value and error bar: the mean over seeds and its 95 % interval (0 for one seed).
void add(viz::BarSeries& to, const evaluate::Interval& i, double scale = 1) {
  to.values.push_back(scale * i.mean);
  to.deviations.push_back(scale * i.half);
}

viz::ReportSection success_section(const evaluate::SplitEvaluation& split, const evaluate::SplitSummary& s) {
  viz::ReportSection success{.heading = split.split + ": success per category (paper Fig. 9)"};
  success.table = s.success;
  viz::BarChart bars{.title = "accepted, and each generator's own candidates accepted (scenarios without a seed)",
                     .unit = "%"};
  viz::BarSeries accepted{"accepted (any route)", {}, {}};
  for (const auto& [c, x] : present(s.figures)) {
    bars.groups.emplace_back(model::to_string(c));
    add(accepted, x->accepted, 100);
  }
  bars.series.push_back(accepted);
  for (const auto& label : split.runs.empty() ? std::vector<std::string>{} : split.runs.front().scored) {
    viz::BarSeries v{label + " alone", {}, {}};
    for (const auto& [c, x] : present(s.figures)) add(v, x->scored.contains(label) ? x->scored.at(label) : evaluate::Interval{}, 100);
    bars.series.push_back(v);
  }
  success.figures.push_back(viz::bar_chart_svg(bars));
  return success;
}

viz::ReportSection t_gen_section(const evaluate::SplitEvaluation& split, const evaluate::SplitSummary& s,
                                 const evaluate::HumanModel& human) {
  viz::ReportSection gen{.heading = split.split + ": t_gen, the time until an accepted procedure exists (paper Table I)"};
  gen.table = s.t_gen;
  viz::BarChart bars{.title = "t_gen as a share of the nominal makespan t", .unit = "% of t"};
  std::vector<viz::BarSeries> series(4);
  series[0].name = "mend (measured + simulated)";
  series[1].name = "human model: programming";
  series[2].name = "the paper's LLM";
  series[3].name = "the paper's human";
  auto paper = [](viz::BarSeries& to, std::pair<double, double> m) {
    to.values.push_back(100 * m.first);
    to.deviations.push_back(100 * m.second);
  };
  for (const auto& [c, x] : present(s.figures)) {
    bars.groups.emplace_back(model::to_string(c));
    add(series[0], x->t_gen, 100);
    add(series[1], x->t_gen_human, 100);
    paper(series[2], evaluate::paper_llm_t_gen().at(c));
    paper(series[3], human.programming.at(c));
  }
  bars.series = series;
  gen.facts.push_back("bars: mend and the human model as the mean over seeds with its 95 % interval; the paper's "
                      "columns as their mean ± sd");
  gen.figures.push_back(viz::bar_chart_svg(bars));
  return gen;
}

viz::ReportSection makespan_section(const evaluate::SplitEvaluation& split, const evaluate::SplitSummary& s) {
  viz::ReportSection made{.heading = split.split + ": t', the new makespan (paper Fig. 10)"};
  if (!split.runs.empty())
    made.facts.push_back("nominal makespan t = " + format_number(split.runs.front().nominal, 1) +
                         " s; both recover with the same procedure, mend after its t_gen, the human after its "
                         "availability delay and programming time");
  made.table = s.makespan;
  viz::BarChart bars{.title = "t' per category, mean over seeds with its 95 % interval", .unit = "s"};
  std::vector<viz::BarSeries> series(2);
  series[0].name = "mend";
  series[1].name = "human-programmed";
  for (const auto& [c, x] : present(s.figures)) {
    bars.groups.emplace_back(model::to_string(c));
    add(series[0], x->makespan);
    add(series[1], x->makespan_human);
  }
  bars.series = series;
  made.figures.push_back(viz::bar_chart_svg(bars));
  return made;
}

viz::ReportSection spread_section(const evaluate::Evaluation& e, std::size_t samples) {
  viz::ReportSection spread{.heading = "Robustness: each plan's makespan under sampled durations"};
  spread.facts.push_back(std::to_string(samples) +
                         " runs per plan, each task's duration drawn from its model, the plan's allocation and "
                         "order kept; seed " + std::to_string(e.seed));
  std::vector<viz::SpreadRow> rows{{"nominal plan", e.nominal_spread.min, e.nominal_spread.mean, e.nominal_spread.p90,
                                    e.nominal_spread.max, e.nominal}};
  for (const auto& o : e.outcomes)
    if (o.handled && o.spread.samples > 0)
      rows.push_back({o.name, o.spread.min, o.spread.mean, o.spread.p90, o.spread.max,
                      o.handled->after.schedule.makespan});
  spread.figures.push_back(viz::spread_chart_svg("makespan spread of the nominal plan and each recovered plan", rows));
  return spread;
}

viz::ReportSection case_section(const evaluate::Evaluation& e, const evaluate::SplitSummary& s) {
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

viz::ReportSection scenario_section(const std::string& split, const evaluate::ScenarioOutcome& o, std::uint64_t seed) {
  viz::ReportSection s{.heading = split + ", " + std::string(model::to_string(o.category)) + ": " + o.name};
  s.facts.push_back(std::string(o.success() ? "accepted" : "NOT accepted") + " (" +
                    std::string(evaluate::route_name(o)) + "; seed " + std::to_string(seed) +
                    (o.seeded ? "; its own seed withheld" : "") + "); " + o.origin);
  for (const auto& finding : o.findings) s.facts.push_back("finding: " + finding);
  for (const auto& [label, a] : o.scored)
    s.facts.push_back(label + " alone: " + (a.success ? "accepted" : "rejected: " + a.why));
  if (!o.handled) return s;
  s.facts.push_back("t_gen " + format_number(o.t_gen, 1) + " s: measured " + format_number(o.t_measured, 3) +
                    " s, simulated review " + format_number(o.t_review, 1) + " s, expert's wait " +
                    format_number(o.t_expert_wait, 1) + " s and writing " + format_number(o.t_writing, 1) +
                    " s (human model " + format_number(o.t_gen_human, 1) + " s after waiting " +
                    format_number(o.t_wait_human, 1) + " s); t' " + format_number(o.makespan, 1) + " s (human " +
                    format_number(o.makespan_human, 1) + " s); " + std::to_string(o.undo) + " undo, " +
                    std::to_string(o.redo) + " redo, " + std::to_string(o.recovery) + " recovery tasks");
  const execute::HandledContingency& h = *o.handled;
  s.code = procedure::print_code(h.procedures);
  s.charts.push_back({"before", &h.before.cell, &h.before.schedule, &h.before.state});
  s.charts.push_back({"after", &h.after.cell, &h.after.schedule, &h.after.state});
  return s;
}

}  // namespace

std::string evaluation_page(const std::vector<evaluate::SplitEvaluation>& splits, const evaluate::Summary& summary,
                            const evaluate::EvalOptions& options) {
  viz::RunReport page;
  page.title = "mend eval";
  for (const auto& split : splits) page.title += " " + split.split;
  page.summary = summary.notes;
  viz::ReportSection overview{.heading = "The splits side by side"};
  overview.table = summary.splits;
  page.sections.push_back(std::move(overview));
  viz::ReportSection settings{.heading = "Settings"};
  settings.facts = summary.settings;
  page.sections.push_back(std::move(settings));
  for (std::size_t i = 0; i < splits.size(); ++i) {
    const auto& split = splits[i];
    const auto& s = summary.per_split[i];
    viz::ReportSection head{.heading = "Split " + split.split};
    head.facts = s.notes;
    page.sections.push_back(std::move(head));
    page.sections.push_back(success_section(split, s));
    page.sections.push_back(t_gen_section(split, s, options.human));
    page.sections.push_back(makespan_section(split, s));
    if (split.runs.empty()) continue;
    const evaluate::Evaluation& first = split.runs.front();
    if (options.samples > 0) page.sections.push_back(spread_section(first, options.samples));
    if (!first.case_study.empty()) page.sections.push_back(case_section(first, s));
  }
  // The scenarios of each split's first seed, with their procedures and plans.
  for (const auto& split : splits)
    if (!split.runs.empty())
      for (const auto& o : split.runs.front().outcomes)
        page.sections.push_back(scenario_section(split.split, o, split.runs.front().seed));
  return viz::report_html(page);
}

}  // namespace mend::usecase
