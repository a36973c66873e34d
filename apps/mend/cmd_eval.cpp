// mend eval SUITE: the paper's evaluation on a suite of contingency scenarios (docs/eval.md): success per
// category and generator, t_gen and t' against a human programmer, the recovered plans' spread under sampled
// durations, and the case study next to the published figures; as a table, JSON and an offline HTML report.
#include "interrupt.hpp"
#include "llm_choice.hpp"
#include "output.hpp"
#include "seconds_option.hpp"

#include <mend/evaluate/evaluation.hpp>
#include <mend/evaluate/summary.hpp>
#include <mend/usecase/cell_input.hpp>
#include <mend/usecase/eval_report.hpp>
#include <mend/generate/case_based.hpp>
#include <mend/generate/instruction.hpp>
#include <mend/io/output.hpp>
#include <mend/io/suite_io.hpp>
#include <mend/model/number.hpp>
#include <mend/report/json.hpp>

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iostream>
#include <memory>

namespace mend::cli {
namespace {

using model::format_number;
using evaluate::Table;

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

report::Json spread_json(const execute::Distribution& d) {
  return {{"samples", d.samples}, {"mean", d.mean}, {"min", d.min}, {"p90", d.p90}, {"max", d.max}};
}

report::Json mean_sd_json(const evaluate::MeanSd& m) { return {{"mean", m.mean}, {"sd", m.sd}}; }

report::Json table_json(const Table& t) {
  report::Json rows = report::Json::array();
  for (std::size_t r = 1; r < t.size(); ++r) {
    report::Json row = report::Json::object();
    for (std::size_t i = 0; i < t[r].size(); ++i) row[t[0][i]] = t[r][i];
    rows.push_back(std::move(row));
  }
  return rows;
}

report::Json scenario_json(const evaluate::ScenarioOutcome& o) {
  report::Json scored = report::Json::object();
  for (const auto& [label, a] : o.scored) {
    scored[label] = {{"success", a.success}, {"why", a.why}};
    if (a.first_answer_valid) scored[label]["first_answer_valid"] = *a.first_answer_valid;
    if (a.valid_after_repair) scored[label]["valid_after_repair"] = *a.valid_after_repair;
  }
  return {{"name", o.name}, {"category", model::to_string(o.category)}, {"seeded", o.seeded},
          {"success", o.success()}, {"route", evaluate::route_name(o)}, {"origin", o.origin},
          {"findings", o.findings}, {"scored", scored}, {"t_gen", o.t_gen}, {"t_gen_human", o.t_gen_human},
          {"t_wait_human", o.t_wait_human}, {"makespan", o.makespan}, {"makespan_human", o.makespan_human},
          {"nodes", {{"parents", o.parents}, {"undo", o.undo}, {"redo", o.redo}, {"recovery", o.recovery}}},
          {"spread", spread_json(o.spread)}};
}

report::Json evaluation_json(const evaluate::Evaluation& e, const evaluate::Summary& s,
                             const evaluate::EvalOptions& options) {
  report::Json scenarios = report::Json::array();
  for (const auto& o : e.outcomes) scenarios.push_back(scenario_json(o));
  report::Json categories = report::Json::object();
  for (const auto& [c, x] : s.figures)
    categories[std::string(model::to_string(c))] = {
        {"scenarios", x.scenarios}, {"seeded", x.seeded}, {"accepted", x.successes}, {"routes", x.routes},
        {"scored", x.scored}, {"t_gen", mean_sd_json(x.t_gen)}, {"t_gen_human", mean_sd_json(x.t_gen_human)},
        {"makespan", mean_sd_json(x.makespan)}, {"makespan_human", mean_sd_json(x.makespan_human)}};
  return {{"ok", !e.interrupted},
          {"suite", e.suite},
          {"nominal_makespan", e.nominal},
          {"nominal_spread", spread_json(e.nominal_spread)},
          {"seed", options.seed},
          {"sampled_durations", options.sample_durations},
          {"human_model", s.human_model},
          {"categories", categories},
          {"case_study", table_json(s.case_table)},
          {"llm_answers", table_json(s.llm_answers)},
          {"scenarios", scenarios},
          {"diagnostics", report::Json::array()}};
}

void print_text(const EvalArgs& a, const evaluate::Evaluation& e, const evaluate::Summary& s) {
  std::cout << "mend eval " << a.suite << ": " << s.notes.front() << "\n";
  print_table(std::cout, "Success per category (paper Fig. 9):", s.success);
  if (!s.llm_answers.empty()) print_table(std::cout, "The models' answers, valid before and after repair rounds:", s.llm_answers);
  print_table(std::cout, "t_gen, until an accepted procedure exists, as a share of t (paper Table I):", s.t_gen);
  std::cout << "  " << s.human_model << "\n";
  print_table(std::cout, "t', the new makespan (paper Fig. 10):", s.makespan);
  if (a.samples > 0)
    std::cout << "\nRobustness (" << a.samples << " sampled runs per plan): nominal plan mean "
              << format_number(e.nominal_spread.mean, 1) << " s, P90 " << format_number(e.nominal_spread.p90, 1)
              << " s, max " << format_number(e.nominal_spread.max, 1) << " s; each recovered plan's figures are in "
              << "the JSON and the report\n";
  print_table(std::cout, "Case study (paper Section VII-E):", s.case_table);
  std::size_t rejected = 0;
  for (const auto& o : e.outcomes)
    if (!o.success()) {
      if (rejected++ == 0) std::cout << "\nNot accepted:\n";
      std::cout << "  " << model::to_string(o.category) << " '" << o.name << "' (" << evaluate::route_name(o)
                << "): " << (o.findings.empty() ? std::string("-") : o.findings.front()) << "\n";
    }
  if (!a.report.empty()) std::cout << "\nreport: " << a.report << "\n";
}

// The suite with its cell, keeping only the categories --only names.
struct LoadedSuite {
  model::Suite suite;
  std::optional<io::LoadedCell> cell;
};

std::expected<LoadedSuite, model::Error> load_suite(const EvalArgs& a, io::Compat compat) {
  LoadedSuite out;
  auto suite = io::read_suite(a.suite, [&](const std::filesystem::path& path) -> std::expected<const model::Cell*, model::Error> {
    auto cell = usecase::load({.path = path.string()}, compat);
    if (!cell) {
      model::Error e = cell.error();
      e.message = path.string() + ": " + e.message;
      return std::unexpected(std::move(e));
    }
    out.cell = std::move(*cell);
    return &out.cell->cell;
  });
  if (!suite) return std::unexpected(suite.error());
  out.suite = std::move(*suite);
  if (!a.only.empty())
    std::erase_if(out.suite.scenarios, [&](const model::SuiteScenario& s) {
      return std::ranges::find(a.only, std::string(model::to_string(*s.contingency.category))) == a.only.end();
    });
  return out;
}

evaluate::EvalOptions eval_options(const EvalArgs& a, io::Compat compat, const std::atomic<bool>* cancel) {
  evaluate::EvalOptions options;
  options.seed = a.seed;
  options.samples = a.samples;
  options.sample_durations = a.sampled;
  options.time_limit_s = a.time_limit;
  options.validate = usecase::validate_options(compat);
  options.cancel = cancel;
  const bool terminal = isatty(STDERR_FILENO) != 0;
  options.progress = [terminal](std::size_t i, std::size_t n, const std::string& name) {
    if (terminal)
      std::cerr << "\r\033[K" << "eval: " << i + 1 << "/" << n << " " << name << std::flush;
    else if ((i + 1) % 10 == 0 || i + 1 == n)  // a log gets a line per ten scenarios
      std::cerr << "eval: " << i + 1 << " of " << n << " scenarios done\n";
  };
  return options;
}

// The generators the evaluation runs and scores: with an LLM, its code and tree formats are scored too.
struct EvalGenerators {
  generate::CaseBasedGenerator case_based;
  generate::InstructionReader reader;
  usecase::GeneratorChoice choice;
  evaluate::Generators generators;
};

std::expected<void, model::Error> choose(EvalGenerators& g, const usecase::LlmSettings& llm) {
  if (auto configured = g.choice.configure(llm); !configured) return configured;
  g.generators = {.main = &g.choice.generator(generate::LlmFormat::code, g.case_based),
                  .instruction_reader = &g.choice.generator(generate::LlmFormat::language, g.reader),
                  .scored = {{"case-based", &g.case_based}}};
  if (const auto* code = g.choice.llm_only(generate::LlmFormat::code)) g.generators.scored.emplace_back("llm-code", code);
  if (const auto* tree = g.choice.llm_only(generate::LlmFormat::tree)) g.generators.scored.emplace_back("llm-tree", tree);
  announce(g.choice, "eval");
  return {};
}

int run(const EvalArgs& a, const GlobalOptions& global) {
  const StopOnInterrupt interrupt;
  auto loaded = load_suite(a, global.compat);
  if (!loaded) return report_error(a.suite, loaded.error(), a.json);
  const model::Cell& cell = loaded->cell->cell;
  // A repository of its own, holding only the suite's seeds: the user's repository is never touched.
  const TemporaryFolder scratch("mend-eval");
  if (scratch.path().empty())
    return report_usage("eval", std::string("cannot make a temporary folder in $TMPDIR or /tmp (") +
                                    std::strerror(errno) + ")",
                        a.json);
  const std::filesystem::path db = scratch.path() / "eval.db";
  auto repo = repository::Repository::open(db);
  if (!repo) return report_error(db.string(), repo.error(), a.json);
  const evaluate::EvalOptions options = eval_options(a, global.compat, interrupt.flag());
  auto seeded = evaluate::seed_repository(*repo, loaded->suite, cell, options.validate);
  if (!seeded) return report_error(a.suite, seeded.error(), a.json);
  EvalGenerators g;
  if (auto chosen = choose(g, a.llm); !chosen) return report_usage("eval", chosen.error().str(), a.json);
  auto e = evaluate::evaluate(loaded->suite, cell, *repo, g.generators, options);
  if (isatty(STDERR_FILENO) != 0) std::cerr << "\n";
  if (!e) return report_error(a.suite, e.error(), a.json);
  const evaluate::Summary summary = evaluate::summarise(*e, {cell.name, *seeded, &options});
  if (!a.report.empty())
    if (auto written = io::write_outputs({{a.report, usecase::evaluation_page(*e, summary, options)}},
                                         {a.suite, loaded->suite.cell});
        !written)
      return report_error(a.report, written.error(), a.json);
  const int code = e->interrupted ? Exit::problems : Exit::ok;
  if (a.json) return print_json(evaluation_json(*e, summary, options), code);
  print_text(a, *e, summary);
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
