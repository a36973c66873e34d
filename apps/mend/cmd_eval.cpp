// mend eval SUITE: the paper's evaluation on a suite of contingency scenarios (docs/eval.md): success per
// category and generator, t_gen and t' against a human programmer, the recovered plans' spread under sampled
// durations, and the case study next to the published figures; as a table, JSON and an offline HTML report.
#include "interrupt.hpp"
#include "llm_choice.hpp"
#include "output.hpp"
#include "seconds_option.hpp"

#include <mend/evaluate/evaluation.hpp>
#include <mend/usecase/cell_input.hpp>
#include <mend/generate/case_based.hpp>
#include <mend/generate/instruction.hpp>
#include <mend/io/output.hpp>
#include <mend/io/suite_io.hpp>
#include <mend/model/number.hpp>
#include <mend/procedure/syntax.hpp>
#include <mend/report/json.hpp>
#include <mend/viz/charts.hpp>
#include <mend/viz/report.hpp>

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

namespace mend::cli {
namespace {

using model::Category;
using model::format_number;

constexpr Category categories[] = {Category::agent, Category::task, Category::motion, Category::part, Category::misc};

// The paper's Table I, LLM column (t_gen as a fraction of t: mean, sd).
const std::map<Category, std::pair<double, double>> paper_llm{{Category::agent, {0.01, 0.01}},
                                                              {Category::task, {0.02, 0.03}},
                                                              {Category::motion, {0.03, 0.04}},
                                                              {Category::part, {0.03, 0.03}},
                                                              {Category::misc, {0.05, 0.04}}};

struct EvalArgs {
  std::string suite;
  std::uint64_t seed = 1;
  std::size_t samples = 1000;
  bool sampled = false;
  double time_limit = 10;
  std::string report;
  bool json = false;
  std::vector<std::string> only;
  usecase::LlmSettings llm;
};

struct MeanSd {
  double mean = 0, sd = 0;
  std::size_t n = 0;
};

MeanSd mean_sd(const std::vector<double>& xs) {
  MeanSd m;
  m.n = xs.size();
  if (xs.empty()) return m;
  for (double x : xs) m.mean += x;
  m.mean /= static_cast<double>(xs.size());
  for (double x : xs) m.sd += (x - m.mean) * (x - m.mean);
  m.sd = xs.size() > 1 ? std::sqrt(m.sd / static_cast<double>(xs.size() - 1)) : 0;
  return m;
}

// Every figure of the evaluation per category, computed once for the table, the JSON and the report.
struct CategoryFigures {
  std::size_t scenarios = 0, seeded = 0, successes = 0;
  std::map<std::string, std::size_t> routes;
  std::map<std::string, std::size_t> scored;  // first-attempt successes by generator
  MeanSd t_gen, t_gen_human, makespan, makespan_human, p90;
};

std::map<Category, CategoryFigures> figures_of(const evaluate::Evaluation& e) {
  std::map<Category, CategoryFigures> out;
  std::map<Category, std::vector<double>> gen, gen_human, made, made_human, p90;
  for (const auto& o : e.outcomes) {
    auto& f = out[o.category];
    ++f.scenarios;
    f.seeded += o.seeded ? 1 : 0;
    f.successes += o.success() ? 1 : 0;
    ++f.routes[o.route];
    for (const auto& [label, attempt] : o.scored) f.scored[label] += attempt.success ? 1 : 0;
    if (o.route == "failed") continue;
    gen[o.category].push_back(o.t_gen / e.nominal);
    gen_human[o.category].push_back((o.t_gen_human) / e.nominal);
    made[o.category].push_back(o.makespan);
    if (o.makespan_human > 0) made_human[o.category].push_back(o.makespan_human);
    if (o.spread.samples > 0) p90[o.category].push_back(o.spread.p90);
  }
  for (auto& [c, f] : out) {
    f.t_gen = mean_sd(gen[c]);
    f.t_gen_human = mean_sd(gen_human[c]);
    f.makespan = mean_sd(made[c]);
    f.makespan_human = mean_sd(made_human[c]);
    f.p90 = mean_sd(p90[c]);
  }
  return out;
}

std::string plus_t(const MeanSd& m) { return "+" + format_number(m.mean, 3) + "t ± " + format_number(m.sd, 3) + "t"; }
std::string plus_t(std::pair<double, double> m) {
  return "+" + format_number(m.first, 2) + "t ± " + format_number(m.second, 2) + "t";
}
std::string percent(std::size_t part, std::size_t whole) {
  return whole == 0 ? "-" : format_number(100.0 * static_cast<double>(part) / static_cast<double>(whole), 0) + " %";
}

const evaluate::ScenarioOutcome* case_study(const evaluate::Evaluation& e) {
  for (const auto& o : e.outcomes)
    if (o.name == e.case_study) return &o;
  return nullptr;
}

// The tables, as rows of cells (the first the header): the terminal and the report print the same ones.
using Table = std::vector<std::vector<std::string>>;

Table success_table(const evaluate::Evaluation& e, const std::map<Category, CategoryFigures>& f) {
  Table t{{"category", "scenarios", "accepted", "from the repository", "generated", "by instruction", "failed"}};
  for (const auto& label : e.scored) t[0].push_back(label + " alone");
  for (Category c : categories) {
    if (!f.contains(c)) continue;
    const auto& x = f.at(c);
    auto route = [&](const char* r) { return x.routes.contains(r) ? std::to_string(x.routes.at(r)) : "0"; };
    std::vector<std::string> row{std::string(model::to_string(c)), std::to_string(x.scenarios),
                                 std::to_string(x.successes) + " (" + percent(x.successes, x.scenarios) + ")",
                                 route("repository"), route("generated"), route("instruction"), route("failed")};
    for (const auto& label : e.scored) {
      const std::size_t n = x.scored.contains(label) ? x.scored.at(label) : 0;
      row.push_back(std::to_string(n) + "/" + std::to_string(x.scenarios) + " (" + percent(n, x.scenarios) + ")");
    }
    t.push_back(std::move(row));
  }
  return t;
}

Table t_gen_table(const std::map<Category, CategoryFigures>& f, const evaluate::HumanModel& human) {
  Table t{{"category", "mend t_gen", "human model t_gen", "paper: LLM", "paper: human"}};
  for (Category c : categories) {
    if (!f.contains(c)) continue;
    const auto& x = f.at(c);
    t.push_back({std::string(model::to_string(c)), plus_t(x.t_gen), plus_t(x.t_gen_human), plus_t(paper_llm.at(c)),
                 plus_t(human.programming.at(c))});
  }
  return t;
}

Table makespan_table(const evaluate::Evaluation& e, const std::map<Category, CategoryFigures>& f) {
  Table t{{"category", "mend t' (s)", "human t' (s)", "mend over t", "human over t", "recovered plans' P90 (s)"}};
  auto over = [&](const MeanSd& m) { return m.n == 0 ? "-" : "+" + format_number(100 * (m.mean - e.nominal) / e.nominal, 1) + " %"; };
  for (Category c : categories) {
    if (!f.contains(c)) continue;
    const auto& x = f.at(c);
    t.push_back({std::string(model::to_string(c)), format_number(x.makespan.mean, 1) + " ± " + format_number(x.makespan.sd, 1),
                 format_number(x.makespan_human.mean, 1) + " ± " + format_number(x.makespan_human.sd, 1),
                 over(x.makespan), over(x.makespan_human), x.p90.n ? format_number(x.p90.mean, 1) : "-"});
  }
  return t;
}

Table case_table(const evaluate::Evaluation& e) {
  Table t{{"what", "nodes", "makespan (s)", "over nominal", "source"}};
  if (const auto* o = case_study(e))
    t.push_back({"mend on this suite's cell: " + o->name + " at its detection time",
                 std::to_string(o->nodes()) + " (" + std::to_string(o->parents) + " parents, " + std::to_string(o->undo) +
                     " undo, " + std::to_string(o->redo) + " redo, " + std::to_string(o->recovery) + " recovery)",
                 format_number(o->makespan, 1), "+" + format_number(100 * (o->makespan - e.nominal) / e.nominal, 1) + " %",
                 "this run"});
  for (const auto& r : e.references)
    t.push_back({r.what, format_number(r.nodes), format_number(r.makespan), "+" + format_number(r.increase_percent) + " %",
                 r.source});
  return t;
}

void print_table(std::ostream& out, const std::string& title, const Table& t) {
  out << "\n" << title << "\n";
  std::vector<std::size_t> widths;
  for (const auto& row : t)
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (widths.size() <= i) widths.push_back(0);
      widths[i] = std::max(widths[i], row[i].size());
    }
  for (const auto& row : t) {
    out << " ";
    for (std::size_t i = 0; i < row.size(); ++i)
      out << " " << row[i] << std::string(widths[i] - row[i].size() + (i + 1 < row.size() ? 1 : 0), ' ');
    out << "\n";
  }
}

std::string human_model_text(const evaluate::HumanModel& h) {
  return "human programmer model: programming time per category from the paper's Table I (human column; agent and task "
         "0.10t ± 0.03t, motion and part 0.12t ± 0.03t, misc 0.08t ± 0.02t; normal, cut at 0), after an availability "
         "delay, lognormal with median " + format_number(h.availability.median_s) + " s and sigma " +
         format_number(h.availability.sigma) + ", capped at " + format_number(h.availability.cap_s) +
         " s (the paper's Fig. 10 gives the form and the 10-minute cap; the median and sigma are ours)";
}

std::string report_page(const evaluate::Evaluation& e, const std::map<Category, CategoryFigures>& f,
                        const evaluate::EvalOptions& options, const std::vector<std::string>& notes) {
  viz::RunReport page;
  page.title = "mend eval: " + e.suite;
  page.summary = notes;
  viz::ReportSection success{.heading = "Success per category (paper Fig. 9)"};
  success.table = success_table(e, f);
  viz::BarChart bars{.title = "accepted, and each generator's own candidates accepted", .unit = "%"};
  std::vector<double> accepted;
  for (Category c : categories)
    if (f.contains(c)) {
      bars.groups.emplace_back(model::to_string(c));
      accepted.push_back(100.0 * static_cast<double>(f.at(c).successes) / static_cast<double>(f.at(c).scenarios));
    }
  bars.series.push_back({"accepted (any route)", accepted, {}});
  for (const auto& label : e.scored) {
    std::vector<double> v;
    for (Category c : categories)
      if (f.contains(c))
        v.push_back(100.0 * static_cast<double>(f.at(c).scored.contains(label) ? f.at(c).scored.at(label) : 0) /
                    static_cast<double>(f.at(c).scenarios));
    bars.series.push_back({label + " alone", v, {}});
  }
  success.figures.push_back(viz::bar_chart_svg(bars));
  page.sections.push_back(std::move(success));

  viz::ReportSection gen{.heading = "t_gen, the time until an accepted procedure exists (paper Table I)"};
  gen.facts.push_back(human_model_text(options.human));
  gen.table = t_gen_table(f, options.human);
  viz::BarChart gen_bars{.title = "t_gen as a share of the nominal makespan t", .unit = "% of t"};
  std::vector<viz::BarSeries> gs(4);
  gs[0].name = "mend";
  gs[1].name = "human model";
  gs[2].name = "paper: LLM";
  gs[3].name = "paper: human";
  for (Category c : categories) {
    if (!f.contains(c)) continue;
    gen_bars.groups.emplace_back(model::to_string(c));
    const auto& x = f.at(c);
    gs[0].values.push_back(100 * x.t_gen.mean), gs[0].deviations.push_back(100 * x.t_gen.sd);
    gs[1].values.push_back(100 * x.t_gen_human.mean), gs[1].deviations.push_back(100 * x.t_gen_human.sd);
    gs[2].values.push_back(100 * paper_llm.at(c).first), gs[2].deviations.push_back(100 * paper_llm.at(c).second);
    gs[3].values.push_back(100 * options.human.programming.at(c).first);
    gs[3].deviations.push_back(100 * options.human.programming.at(c).second);
  }
  gen_bars.series = gs;
  gen.figures.push_back(viz::bar_chart_svg(gen_bars));
  page.sections.push_back(std::move(gen));

  viz::ReportSection made{.heading = "t', the new makespan (paper Fig. 10)"};
  made.facts.push_back("nominal makespan t = " + format_number(e.nominal, 1) + " s; both recover with the same procedure, "
                       "mend after its t_gen, the human after its availability delay and programming time");
  made.table = makespan_table(e, f);
  viz::BarChart made_bars{.title = "t' per category, mean ± sd", .unit = "s"};
  std::vector<viz::BarSeries> ms(2);
  ms[0].name = "mend";
  ms[1].name = "human-programmed";
  for (Category c : categories) {
    if (!f.contains(c)) continue;
    made_bars.groups.emplace_back(model::to_string(c));
    ms[0].values.push_back(f.at(c).makespan.mean), ms[0].deviations.push_back(f.at(c).makespan.sd);
    ms[1].values.push_back(f.at(c).makespan_human.mean), ms[1].deviations.push_back(f.at(c).makespan_human.sd);
  }
  made_bars.series = ms;
  made.figures.push_back(viz::bar_chart_svg(made_bars));
  page.sections.push_back(std::move(made));

  if (options.samples > 0) {
    viz::ReportSection spread{.heading = "Robustness: each plan's makespan under sampled durations"};
    spread.facts.push_back(std::to_string(options.samples) + " runs per plan, each task's duration drawn from its model, "
                           "the plan's allocation and order kept");
    std::vector<viz::SpreadRow> rows{{"nominal plan", e.nominal_spread.min, e.nominal_spread.mean, e.nominal_spread.p90,
                                      e.nominal_spread.max, e.nominal}};
    for (const auto& o : e.outcomes)
      if (o.handled && o.spread.samples > 0)
        rows.push_back({o.name, o.spread.min, o.spread.mean, o.spread.p90, o.spread.max, o.handled->after.schedule.makespan});
    spread.figures.push_back(viz::spread_chart_svg("makespan spread of the nominal plan and each recovered plan", rows));
    page.sections.push_back(std::move(spread));
  }

  viz::ReportSection study{.heading = "Case study: " + e.case_study};
  study.table = case_table(e);
  if (const auto* o = case_study(e); o && o->handled) {
    study.code = procedure::print_code(o->handled->procedures);
    study.charts.push_back({"the plan before", &o->handled->before.cell, &o->handled->before.schedule, &o->handled->before.state});
    study.charts.push_back({"the plan after", &o->handled->after.cell, &o->handled->after.schedule, &o->handled->after.state});
  }
  page.sections.push_back(std::move(study));

  for (const auto& o : e.outcomes) {
    viz::ReportSection s{.heading = std::string(model::to_string(o.category)) + ": " + o.name};
    s.facts.push_back(std::string(o.success() ? "accepted" : "NOT accepted") + " (" + o.route + "); " + o.origin);
    for (const auto& finding : o.findings) s.facts.push_back("finding: " + finding);
    for (const auto& [label, a] : o.scored)
      s.facts.push_back(label + " alone: " + (a.success ? "accepted" : "rejected: " + a.why));
    if (o.handled) {
      s.facts.push_back("t_gen " + format_number(o.t_gen, 1) + " s (human model " + format_number(o.t_gen_human, 1) +
                        " s after waiting " + format_number(o.t_wait_human, 1) + " s); t' " + format_number(o.makespan, 1) +
                        " s (human " + format_number(o.makespan_human, 1) + " s); " + std::to_string(o.undo) + " undo, " +
                        std::to_string(o.redo) + " redo, " + std::to_string(o.recovery) + " recovery tasks");
      s.code = procedure::print_code(o.handled->procedures);
      s.charts.push_back({"before", &o.handled->before.cell, &o.handled->before.schedule, &o.handled->before.state});
      s.charts.push_back({"after", &o.handled->after.cell, &o.handled->after.schedule, &o.handled->after.state});
    }
    page.sections.push_back(std::move(s));
  }
  return viz::report_html(page);
}

report::Json spread_json(const execute::Distribution& d) {
  return {{"samples", d.samples}, {"mean", d.mean}, {"min", d.min}, {"p90", d.p90}, {"max", d.max}};
}

report::Json table_json(const Table& t) {
  report::Json rows = report::Json::array();
  for (std::size_t r = 1; r < t.size(); ++r) {
    report::Json row = report::Json::object();
    for (std::size_t i = 0; i < t[r].size(); ++i) row[t[0][i]] = t[r][i];
    rows.push_back(std::move(row));
  }
  return rows;
}

report::Json evaluation_json(const evaluate::Evaluation& e, const std::map<Category, CategoryFigures>& f,
                             const evaluate::EvalOptions& options) {
  report::Json scenarios = report::Json::array();
  for (const auto& o : e.outcomes) {
    report::Json scored = report::Json::object();
    for (const auto& [label, a] : o.scored) scored[label] = {{"success", a.success}, {"why", a.why}};
    scenarios.push_back({{"name", o.name}, {"category", model::to_string(o.category)}, {"seeded", o.seeded},
                         {"success", o.success()}, {"route", o.route}, {"origin", o.origin}, {"findings", o.findings},
                         {"scored", scored}, {"t_gen", o.t_gen}, {"t_gen_human", o.t_gen_human},
                         {"t_wait_human", o.t_wait_human}, {"makespan", o.makespan},
                         {"makespan_human", o.makespan_human},
                         {"nodes", {{"parents", o.parents}, {"undo", o.undo}, {"redo", o.redo}, {"recovery", o.recovery}}},
                         {"spread", spread_json(o.spread)}});
  }
  report::Json categories_json = report::Json::object();
  for (const auto& [c, x] : f)
    categories_json[std::string(model::to_string(c))] = {
        {"scenarios", x.scenarios}, {"seeded", x.seeded}, {"accepted", x.successes}, {"routes", x.routes},
        {"scored", x.scored}, {"t_gen", {{"mean", x.t_gen.mean}, {"sd", x.t_gen.sd}}},
        {"t_gen_human", {{"mean", x.t_gen_human.mean}, {"sd", x.t_gen_human.sd}}},
        {"makespan", {{"mean", x.makespan.mean}, {"sd", x.makespan.sd}}},
        {"makespan_human", {{"mean", x.makespan_human.mean}, {"sd", x.makespan_human.sd}}}};
  return {{"ok", !e.interrupted},
          {"suite", e.suite},
          {"nominal_makespan", e.nominal},
          {"nominal_spread", spread_json(e.nominal_spread)},
          {"seed", options.seed},
          {"sampled_durations", options.sample_durations},
          {"human_model", human_model_text(options.human)},
          {"categories", categories_json},
          {"case_study", table_json(case_table(e))},
          {"scenarios", scenarios},
          {"diagnostics", report::Json::array()}};
}

int run(const EvalArgs& a, const GlobalOptions& global) {
  const StopOnInterrupt interrupt;
  std::optional<io::LoadedCell> loaded;
  auto suite = io::read_suite(a.suite, [&](const std::filesystem::path& path) -> std::expected<const model::Cell*, model::Error> {
    auto cell = usecase::load({.path = path.string()}, global.compat);
    if (!cell) {
      model::Error e = cell.error();
      e.message = path.string() + ": " + e.message;
      return std::unexpected(std::move(e));
    }
    loaded = std::move(*cell);
    return &loaded->cell;
  });
  if (!suite) return report_error(a.suite, suite.error(), a.json);
  if (!a.only.empty())
    std::erase_if(suite->scenarios, [&](const model::SuiteScenario& s) {
      return std::ranges::find(a.only, std::string(model::to_string(*s.contingency.category))) == a.only.end();
    });
  const model::Cell& cell = loaded->cell;

  // A repository of its own, holding only the suite's seeds: the user's repository is never touched.
  const TemporaryFolder scratch("mend-eval");
  if (scratch.path().empty())
    return report_usage("eval", std::string("cannot make a temporary folder in $TMPDIR or /tmp (") +
                                    std::strerror(errno) + ")",
                        a.json);
  const std::filesystem::path& folder = scratch.path();
  auto repo = repository::Repository::open(folder / "eval.db");
  if (!repo) return report_error((folder / "eval.db").string(), repo.error(), a.json);
  evaluate::EvalOptions options;
  options.seed = a.seed;
  options.samples = a.samples;
  options.sample_durations = a.sampled;
  options.time_limit_s = a.time_limit;
  options.validate = usecase::validate_options(global.compat);
  options.cancel = interrupt.flag();
  auto seeded = evaluate::seed_repository(*repo, *suite, cell, options.validate);
  if (!seeded) return report_error(a.suite, seeded.error(), a.json);

  const generate::CaseBasedGenerator case_based;
  const generate::InstructionReader reader;
  usecase::GeneratorChoice choice;
  if (auto configured = choice.configure(a.llm); !configured) return report_usage("eval", configured.error().str(), a.json);
  evaluate::Generators generators{.main = &choice.generator(generate::LlmFormat::code, case_based),
                                  .instruction_reader = &choice.generator(generate::LlmFormat::language, reader),
                                  .scored = {{"case-based", &case_based}}};
  if (const auto* code = choice.llm_only(generate::LlmFormat::code)) generators.scored.emplace_back("llm-code", code);
  if (const auto* tree = choice.llm_only(generate::LlmFormat::tree)) generators.scored.emplace_back("llm-tree", tree);
  announce(choice, "eval");
  const bool terminal = isatty(STDERR_FILENO) != 0;
  options.progress = [&](std::size_t i, std::size_t n, const std::string& name) {
    if (terminal)
      std::cerr << "\r\033[K" << "eval: " << i + 1 << "/" << n << " " << name << std::flush;
    else if ((i + 1) % 10 == 0 || i + 1 == n)  // a log gets a line per ten scenarios
      std::cerr << "eval: " << i + 1 << " of " << n << " scenarios done\n";
  };
  auto e = evaluate::evaluate(*suite, cell, *repo, generators, options);
  if (terminal) std::cerr << "\n";
  if (!e) return report_error(a.suite, e.error(), a.json);
  const auto f = figures_of(*e);
  std::vector<std::string> notes{
      std::to_string(e->outcomes.size()) + " scenarios on " + cell.name + ", " + std::to_string(*seeded) +
          " of them seeding the repository; nominal makespan t = " + format_number(e->nominal, 1) + " s; seed " +
          std::to_string(a.seed) + (a.sampled ? ", sampled durations" : ", mean durations"),
      "a procedure is accepted when it has every property the scenario states (checked by code), its recovery "
      "undoes and redoes as expected, and the run ends sound; a generator's own success counts its candidates "
      "alone, before any instruction"};
  if (e->interrupted) notes.push_back("interrupted: only the scenarios shown were run");
  if (!a.report.empty())
    if (auto written = io::write_outputs({{a.report, report_page(*e, f, options, notes)}}, {a.suite, suite->cell}); !written)
      return report_error(a.report, written.error(), a.json);
  const int code = e->interrupted ? Exit::problems : Exit::ok;
  if (a.json) return print_json(evaluation_json(*e, f, options), code);
  std::cout << "mend eval " << a.suite << ": " << notes.front() << "\n";
  print_table(std::cout, "Success per category (paper Fig. 9):", success_table(*e, f));
  print_table(std::cout, "t_gen, until an accepted procedure exists, as a share of t (paper Table I):",
              t_gen_table(f, options.human));
  std::cout << "  " << human_model_text(options.human) << "\n";
  print_table(std::cout, "t', the new makespan (paper Fig. 10):", makespan_table(*e, f));
  if (a.samples > 0)
    std::cout << "\nRobustness (" << a.samples << " sampled runs per plan): nominal plan mean "
              << format_number(e->nominal_spread.mean, 1) << " s, P90 " << format_number(e->nominal_spread.p90, 1)
              << " s, max " << format_number(e->nominal_spread.max, 1) << " s; each recovered plan's figures are in "
              << "the JSON and the report\n";
  print_table(std::cout, "Case study (paper Section VII-E):", case_table(*e));
  std::size_t rejected = 0;
  for (const auto& o : e->outcomes)
    if (!o.success()) {
      if (rejected++ == 0) std::cout << "\nNot accepted:\n";
      std::cout << "  " << model::to_string(o.category) << " '" << o.name << "' (" << o.route << "): "
                << (o.findings.empty() ? std::string("-") : o.findings.front()) << "\n";
    }
  if (!a.report.empty()) std::cout << "\nreport: " << a.report << "\n";
  return code;
}

const Registration registration{Command{
    "eval",
    [](CLI::App& app, const GlobalOptions& global) -> std::function<int()> {
      app.description("Evaluate mend on a suite of contingency scenarios, as the paper does (success, t_gen, t')");
      app.footer(
          "Each scenario runs the suite's cell through its contingency in a repository of the suite's seed\n"
          "procedures only (a temporary one; yours is not touched). A procedure is accepted when it has the\n"
          "properties the scenario states; when every candidate is rejected, the scenario's expert instruction\n"
          "is read instead. With an LLM configured, its code and tree formats are scored too.\n"
          "Exit codes: 0 done, 1 interrupted, 2 bad usage or unreadable input.");
      auto a = std::make_shared<EvalArgs>();
      app.add_option("suite", a->suite, "Suite file (docs/eval.md), e.g. examples/suites/atv.yaml")->required();
      app.add_option("--seed", a->seed, "Seed of durations, review and human delays")->capture_default_str();
      app.add_option("--samples", a->samples, "Sampled runs per plan for the makespan spread (0: none)")
          ->check(CLI::Range(0, 100000))
          ->capture_default_str();
      app.add_flag("--sampled-durations", a->sampled,
                   "Run each scenario with sampled durations (default: mean durations, so detection times match)");
      app.add_option("--time-limit", a->time_limit, "Planner time limit per plan, seconds")
          ->check(seconds_option(0, 1e6))
          ->capture_default_str();
      app.add_option("--only", a->only, "Only these categories (agent, task, motion, part, misc)")
          ->check(CLI::IsMember({"agent", "task", "motion", "part", "misc"}));
      app.add_option("--report", a->report, "Write the offline HTML report with charts");
      app.add_flag("--json", a->json, "Print the evaluation as one JSON object");
      add_llm_options(app, a->llm);
      return [a, &global] { return run(*a, global); };
    },
    76}};

}  // namespace
}  // namespace mend::cli
