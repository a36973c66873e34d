// mend eval SUITE...: the paper's evaluation on suites of contingency scenarios (docs/eval.md), each suite a
// split (a dev and a held-back one) run once per seed: success per category and generator, t_gen (measured
// and simulated apart) and t' against a human programmer, with 95 % intervals over seeds, the recovered
// plans' spread under sampled durations, and the case study next to the published figures; the splits side by
// side and every setting, as tables, JSON and an offline HTML report.
#include "interrupt.hpp"
#include "llm_choice.hpp"
#include "output.hpp"
#include "seconds_option.hpp"

#include <mend/evaluate/evaluation.hpp>
#include <mend/evaluate/judge_check.hpp>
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

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <iostream>
#include <memory>

namespace mend::cli {
namespace {

using model::format_number;
using evaluate::Table;

struct EvalArgs {
  std::vector<std::string> suites;
  std::uint64_t seed = 1;
  std::size_t seeds = 1;
  std::size_t samples = 1000;
  bool sampled = false;
  double time_limit = 10;
  std::string report;
  bool json = false;
  std::vector<std::string> only;
  usecase::LlmSettings llm;
};

// The width of a cell on a terminal: its UTF-8 characters ("±" is one).
std::size_t width(const std::string& text) {
  return static_cast<std::size_t>(std::ranges::count_if(text, [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
}

void print_table(std::ostream& out, const std::string& title, const Table& t) {
  out << "\n" << title << "\n";
  std::vector<std::size_t> widths;
  for (const auto& row : t)
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (widths.size() <= i) widths.push_back(0);
      widths[i] = std::max(widths[i], width(row[i]));
    }
  for (const auto& row : t) {
    out << " ";
    for (std::size_t i = 0; i < row.size(); ++i)
      out << " " << row[i] << std::string(widths[i] - width(row[i]) + (i + 1 < row.size() ? 1 : 0), ' ');
    out << "\n";
  }
}

report::Json spread_json(const execute::Distribution& d) {
  return {{"samples", d.samples}, {"mean", d.mean}, {"min", d.min}, {"p90", d.p90}, {"max", d.max}};
}

report::Json interval_json(const evaluate::Interval& i) {
  if (i.seeds == 0) return nullptr;
  return {{"mean", i.mean}, {"ci95_half_width", i.seeds > 1 ? report::Json(i.half) : report::Json(nullptr)},
          {"seeds", i.seeds}};
}

report::Json spread_sd_json(const evaluate::Interval& i, const evaluate::MeanSd& spread) {
  report::Json j = interval_json(i);
  if (!j.is_null()) j["sd_over_scenarios"] = spread.sd;
  return j;
}

report::Json intervals_json(const std::map<std::string, evaluate::Interval>& m) {
  report::Json j = report::Json::object();
  for (const auto& [key, i] : m) j[key] = interval_json(i);
  return j;
}

report::Json group_json(const evaluate::GroupFigures& x) {
  return {{"scenarios", x.scenarios},
          {"accepted_share", interval_json(x.accepted)},
          {"routes", intervals_json(x.routes)},
          {"scored_share", intervals_json(x.scored)},
          {"t_gen_measured_s", interval_json(x.t_measured)},
          {"t_gen_simulated_s", interval_json(x.t_simulated)},
          {"t_gen_share_of_t", spread_sd_json(x.t_gen, x.t_gen_spread)},
          {"human_wait_s", interval_json(x.t_wait_human)},
          {"human_t_gen_share_of_t", spread_sd_json(x.t_gen_human, x.t_gen_human_spread)},
          {"makespan_s", spread_sd_json(x.makespan, x.makespan_spread)},
          {"makespan_human_s", spread_sd_json(x.makespan_human, x.makespan_human_spread)},
          {"p90_s", interval_json(x.p90)}};
}

report::Json delay_json(const execute::ReviewDelay& d, std::string_view source) {
  return {{"form", "lognormal"}, {"median_s", d.median_s}, {"sigma", d.sigma}, {"cap_s", d.cap_s}, {"source", source}};
}

// Every setting the figures depend on, the paper's constants marked as the paper's.
report::Json settings_json(const evaluate::EvalOptions& o) {
  auto per_category = [](const std::map<model::Category, std::pair<double, double>>& m) {
    report::Json j = report::Json::object();
    for (const auto& [c, v] : m) j[std::string(model::to_string(c))] = {{"mean", v.first}, {"sd", v.second}};
    return j;
  };
  report::Json seeds = report::Json::array();
  for (std::size_t i = 0; i < std::max<std::size_t>(1, o.seeds); ++i) seeds.push_back(o.seed + i);
  return {{"seeds", seeds},
          {"sampled_durations", o.sample_durations},
          {"samples", o.samples},
          {"k", o.k},
          {"time_limit_s", o.time_limit_s},
          {"review", delay_json(o.review, "this project's choice")},
          {"availability", delay_json(o.human.availability,
                                      "form and cap: the paper's Fig. 10; median and sigma: this project's choice")},
          {"availability_applies_to", {"the expert who writes an instruction", "the human programmer"}},
          {"instruction_writing", delay_json(o.instruction, "this project's choice")},
          {"human_programming_share_of_t", {{"form", "normal, cut at 0"},
                                            {"per_category", per_category(o.human.programming)},
                                            {"source", "the paper's Table I, human column"}}},
          {"paper_llm_t_gen_share_of_t", {{"per_category", per_category(evaluate::paper_llm_t_gen())},
                                          {"source", "the paper's Table I, LLM column (not measured here)"}}},
          {"interval", "95 % Student's t-interval over seeds (n - 1 degrees of freedom); none for one seed"}};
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

report::Json scenario_json(const evaluate::ScenarioOutcome& o, std::uint64_t seed) {
  report::Json scored = report::Json::object();
  for (const auto& [label, a] : o.scored) {
    scored[label] = {{"success", a.success}, {"why", a.why}};
    if (a.first_answer_valid) scored[label]["first_answer_valid"] = *a.first_answer_valid;
    if (a.valid_after_repair) scored[label]["valid_after_repair"] = *a.valid_after_repair;
  }
  return {{"name", o.name}, {"seed", seed}, {"category", model::to_string(o.category)}, {"seeded", o.seeded},
          {"success", o.success()}, {"route", evaluate::route_name(o)}, {"origin", o.origin},
          {"findings", o.findings}, {"scored", scored}, {"t_gen", o.t_gen},
          {"t_gen_parts", {{"measured", o.t_measured}, {"review", o.t_review}, {"expert_wait", o.t_expert_wait},
                           {"writing", o.t_writing}}},
          {"t_gen_human", o.t_gen_human},
          {"t_wait_human", o.t_wait_human}, {"makespan", o.makespan}, {"makespan_human", o.makespan_human},
          {"nodes", {{"parents", o.parents}, {"undo", o.undo}, {"redo", o.redo}, {"recovery", o.recovery}}},
          {"spread", spread_json(o.spread)}};
}

report::Json split_json(const evaluate::SplitEvaluation& split, const evaluate::SplitSummary& s) {
  report::Json scenarios = report::Json::array();
  for (const auto& run : split.runs)
    for (const auto& o : run.outcomes) scenarios.push_back(scenario_json(o, run.seed));
  report::Json categories = report::Json::object();
  for (const auto& [c, x] : s.figures.categories) categories[std::string(model::to_string(c))] = group_json(x);
  const evaluate::Evaluation* first = split.runs.empty() ? nullptr : &split.runs.front();
  return {{"split", split.split},
          {"suite", first ? first->suite : ""},
          {"cell", split.cell},
          {"seed_procedures", split.seed_procedures},
          {"seeds_run", split.runs.size()},
          {"interrupted", split.interrupted()},
          {"nominal_makespan", first ? first->nominal : 0},
          {"nominal_spread", spread_json(first ? first->nominal_spread : execute::Distribution{})},
          {"categories", categories},
          {"without_seed", group_json(s.figures.unseeded)},
          {"seeded", group_json(s.figures.seeded)},
          {"case_study", table_json(s.case_table)},
          {"llm_answers", table_json(s.llm_answers)},
          {"scenarios", scenarios}};
}

report::Json evaluation_json(const std::vector<evaluate::SplitEvaluation>& splits, const evaluate::Summary& s,
                             const evaluate::EvalOptions& options) {
  report::Json per_split = report::Json::array();
  bool interrupted = false;
  for (std::size_t i = 0; i < splits.size(); ++i) {
    per_split.push_back(split_json(splits[i], s.per_split[i]));
    interrupted = interrupted || splits[i].interrupted();
  }
  return {{"ok", !interrupted},
          {"settings", settings_json(options)},
          {"notes", s.notes},
          {"side_by_side", table_json(s.splits)},
          {"splits", per_split},
          {"diagnostics", report::Json::array()}};
}

void print_split(const evaluate::SplitEvaluation& split, const evaluate::SplitSummary& s, std::size_t samples) {
  std::cout << "\n== " << s.notes.front() << "\n";
  for (std::size_t i = 1; i < s.notes.size(); ++i) std::cout << "  " << s.notes[i] << "\n";
  print_table(std::cout, "Success per category (paper Fig. 9):", s.success);
  if (!s.llm_answers.empty()) print_table(std::cout, "The models' answers, valid before and after repair rounds:", s.llm_answers);
  print_table(std::cout, "t_gen, until an accepted procedure exists (paper Table I):", s.t_gen);
  print_table(std::cout, "t', the new makespan (paper Fig. 10):", s.makespan);
  if (samples > 0 && !split.runs.empty()) {
    const auto& nominal = split.runs.front().nominal_spread;
    std::cout << "\nRobustness (" << samples << " sampled runs per plan): nominal plan mean "
              << format_number(nominal.mean, 1) << " s, P90 " << format_number(nominal.p90, 1) << " s, max "
              << format_number(nominal.max, 1) << " s; each recovered plan's figures are in the JSON and the report\n";
  }
  if (s.case_table.size() > 1) print_table(std::cout, "Case study (paper Section VII-E):", s.case_table);
  std::size_t rejected = 0;
  if (!split.runs.empty())
    for (const auto& o : split.runs.front().outcomes)
      if (!o.success()) {
        if (rejected++ == 0) std::cout << "\nNot accepted (seed " << split.runs.front().seed << "):\n";
        std::cout << "  " << model::to_string(o.category) << " '" << o.name << "' (" << evaluate::route_name(o)
                  << (o.seeded ? ", seeded" : "") << "): " << (o.findings.empty() ? std::string("-") : o.findings.front())
                  << "\n";
      }
}

void print_text(const EvalArgs& a, const std::vector<evaluate::SplitEvaluation>& splits, const evaluate::Summary& s) {
  std::cout << "mend eval:";
  for (const auto& suite : a.suites) std::cout << " " << suite;
  std::cout << "\n";
  for (const auto& note : s.notes) std::cout << "  " << note << "\n";
  std::cout << "\nSettings:\n";
  for (const auto& line : s.settings) std::cout << "  " << line << "\n";
  print_table(std::cout, "The splits side by side:", s.splits);
  for (std::size_t i = 0; i < splits.size(); ++i) print_split(splits[i], s.per_split[i], a.samples);
  if (!a.report.empty()) std::cout << "\nreport: " << a.report << "\n";
}

// The judge's own check (docs/eval.md): run when the suite names a negative set.
std::expected<std::optional<evaluate::JudgeCheck>, model::Error> judge_check(const model::Suite& suite,
                                                                             const model::Cell& cell,
                                                                             const evaluate::EvalOptions& options) {
  if (std::ranges::none_of(suite.judge_cases, [](const model::JudgeCase& c) { return !c.correct; }))
    return std::nullopt;
  auto cases = suite.judge_cases;
  for (auto& c : evaluate::seed_cases(suite)) cases.push_back(std::move(c));
  return evaluate::check_judge(suite, cell, cases, options);
}

report::Json judge_check_json(const evaluate::JudgeCheck& j) {
  report::Json cases = report::Json::array();
  for (const auto& c : j.cases)
    cases.push_back({{"file", c.judge_case.file.filename().string()}, {"scenario", c.judge_case.scenario},
                     {"correct", c.judge_case.correct}, {"rejected", c.rejected()}, {"findings", c.findings},
                     {"inapplicable", c.inapplicable}});
  return {{"negatives", j.negatives}, {"negatives_rejected", j.negatives_rejected}, {"positives", j.positives},
          {"positives_accepted", j.positives_accepted}, {"inapplicable", j.inapplicable},
          {"precision", j.precision()}, {"recall", j.recall()},
          {"cases", cases}};
}

void print_judge_check(std::ostream& out, const std::string& suite, const evaluate::JudgeCheck& j) {
  out << "\nThe judge on known procedures of " << suite << ": " << j.negatives_rejected << " of " << j.negatives
      << " wrong ones rejected (recall " << format_number(j.recall(), 2) << "), " << j.positives_accepted << " of "
      << j.positives << " correct ones accepted (precision " << format_number(j.precision(), 2) << ")\n";
  for (const auto& c : j.cases)
    if (!c.inapplicable.empty())
      out << "  not counted, it does not apply at " << format_number(c.judge_case.at) << " s: "
          << c.judge_case.file.filename().string() << " ('" << c.judge_case.scenario << "'): " << c.inapplicable << "\n";
    else if (!c.right())
      out << "  " << (c.judge_case.correct ? "correct but rejected: " : "wrong but accepted: ")
          << c.judge_case.file.filename().string() << " ('" << c.judge_case.scenario << "')"
          << (c.findings.empty() ? std::string() : ": " + c.findings.front()) << "\n";
}

// A suite with its cell, keeping only the categories --only names.
struct LoadedSuite {
  std::string file;
  model::Suite suite;
  std::optional<io::LoadedCell> cell;
};

std::expected<LoadedSuite, model::Error> load_suite(const std::string& file, const EvalArgs& a, io::Compat compat) {
  LoadedSuite out;
  out.file = file;
  auto suite = io::read_suite(file, [&](const std::filesystem::path& path) -> std::expected<const model::Cell*, model::Error> {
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
  if (!a.only.empty()) {
    std::erase_if(out.suite.scenarios, [&](const model::SuiteScenario& s) {
      return std::ranges::find(a.only, std::string(model::to_string(*s.contingency.category))) == a.only.end();
    });
    std::erase_if(out.suite.judge_cases, [&](const model::JudgeCase& c) {
      return std::ranges::find(out.suite.scenarios, c.scenario, &model::SuiteScenario::name) == out.suite.scenarios.end();
    });
  }
  return out;
}

evaluate::EvalOptions eval_options(const EvalArgs& a, io::Compat compat, const std::atomic<bool>* cancel) {
  evaluate::EvalOptions options;
  options.seed = a.seed;
  options.seeds = a.seeds;
  options.samples = a.samples;
  options.sample_durations = a.sampled;
  options.time_limit_s = a.time_limit;
  options.validate = usecase::validate_options(compat);
  options.cancel = cancel;
  const bool terminal = isatty(STDERR_FILENO) != 0;
  options.progress = [terminal](std::size_t i, std::size_t n, const std::string& name, std::uint64_t seed) {
    if (terminal)
      std::cerr << "\r\033[K" << "eval: seed " << seed << ", " << i + 1 << "/" << n << " " << name << std::flush;
    else if ((i + 1) % 10 == 0 || i + 1 == n)  // a log gets a line per ten scenarios
      std::cerr << "eval: seed " << seed << ", " << i + 1 << " of " << n << " scenarios done\n";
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
  std::vector<LoadedSuite> suites;
  for (const auto& file : a.suites) {
    auto loaded = load_suite(file, a, global.compat);
    if (!loaded) return report_error(file, loaded.error(), a.json);
    for (const auto& other : suites)
      if (other.suite.split == loaded->suite.split)
        return report_usage("eval", other.file + " and " + file + " are both the split '" + loaded->suite.split +
                                        "': give each suite its own split: key",
                            a.json);
    suites.push_back(std::move(*loaded));
  }
  // A repository of its own per split, holding only the suite's seeds: the user's repository is never touched.
  const TemporaryFolder scratch("mend-eval");
  if (scratch.path().empty())
    return report_usage("eval", std::string("cannot make a temporary folder in $TMPDIR or /tmp (") +
                                    std::strerror(errno) + ")",
                        a.json);
  const evaluate::EvalOptions options = eval_options(a, global.compat, interrupt.flag());
  EvalGenerators g;
  if (auto chosen = choose(g, a.llm); !chosen) return report_usage("eval", chosen.error().str(), a.json);
  std::vector<evaluate::SplitEvaluation> splits;
  for (std::size_t i = 0; i < suites.size(); ++i) {
    const std::filesystem::path db = scratch.path() / ("eval-" + std::to_string(i) + ".db");
    auto repo = repository::Repository::open(db);
    if (!repo) return report_error(db.string(), repo.error(), a.json);
    auto split = evaluate::evaluate_split(suites[i].suite, suites[i].cell->cell, *repo, g.generators, options);
    if (isatty(STDERR_FILENO) != 0) std::cerr << "\n";
    if (!split) return report_error(suites[i].file, split.error(), a.json);
    splits.push_back(std::move(*split));
    if (splits.back().interrupted()) break;
  }
  const evaluate::Summary summary = evaluate::summarise(splits, options);
  if (!a.report.empty())
    if (auto written = io::write_outputs({{a.report, usecase::evaluation_page(splits, summary, options)}},
                                         {a.suites.front(), suites.front().suite.cell});
        !written)
      return report_error(a.report, written.error(), a.json);
  // The judge's own check, for each suite that names a negative set.
  std::vector<std::optional<evaluate::JudgeCheck>> judged;
  for (const auto& loaded : suites) {
    auto checked = judge_check(loaded.suite, loaded.cell->cell, options);
    if (!checked) return report_error(loaded.file, checked.error(), a.json);
    judged.push_back(std::move(*checked));
  }
  const bool interrupted = std::ranges::any_of(splits, &evaluate::SplitEvaluation::interrupted);
  const int code = interrupted ? Exit::problems : Exit::ok;
  if (a.json) {
    report::Json json = evaluation_json(splits, summary, options);
    for (std::size_t i = 0; i < json["splits"].size() && i < judged.size(); ++i)
      if (judged[i]) json["splits"][i]["judge"] = judge_check_json(*judged[i]);
    return print_json(json, code);
  }
  print_text(a, splits, summary);
  for (std::size_t i = 0; i < judged.size(); ++i)
    if (judged[i]) print_judge_check(std::cout, suites[i].file, *judged[i]);
  return code;
}

const Registration registration{Command{
    "eval",
    [](CLI::App& app, const GlobalOptions& global) -> std::function<int()> {
      app.description("Evaluate mend on suites of contingency scenarios, as the paper does (success, t_gen, t')");
      app.footer(
          "Each suite is a split (its split: key), reported side by side. Each scenario runs the suite's cell\n"
          "through its contingency in a repository of the suite's seed procedures but its own (a temporary one;\n"
          "yours is not touched). A procedure is accepted when it has the properties the scenario states; when\n"
          "every candidate is rejected, the scenario's expert instruction is read instead. With an LLM\n"
          "configured, its code and tree formats are scored too. For the paper's figures, with 95 % intervals:\n"
          "  mend eval examples/suites/atv.yaml examples/suites/atv-heldout.yaml --seeds 10\n"
          "Exit codes: 0 done, 1 interrupted, 2 bad usage or unreadable input.");
      auto a = std::make_shared<EvalArgs>();
      app.add_option("suite", a->suites, "Suite files (docs/eval.md), one per split, e.g. examples/suites/atv.yaml")
          ->required();
      app.add_option("--seed", a->seed, "First seed of durations, review and human delays")->capture_default_str();
      app.add_option("--seeds", a->seeds, "Runs per split, with seeds --seed, --seed + 1, ... (95 % intervals from 2)")
          ->check(CLI::Range(1, 1000))
          ->capture_default_str();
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
