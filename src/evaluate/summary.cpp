#include <mend/evaluate/summary.hpp>

#include <mend/model/number.hpp>

#include <algorithm>
#include <cmath>
#include <functional>

namespace mend::evaluate {
namespace {

using model::Category;
using model::format_number;

// The routes in the order the tables show them.
const std::array<std::string_view, 4>& route_names() {
  static const std::array<std::string_view, 4> names{execute::to_string(execute::ApprovalRoute::repository),
                                                     execute::to_string(execute::ApprovalRoute::generated),
                                                     execute::to_string(execute::ApprovalRoute::instruction),
                                                     not_handled};
  return names;
}

// " (CI ±h)" after a figure over two or more seeds; nothing over one.
std::string ci(const Interval& i, int digits, std::string_view unit = "") {
  return i.seeds < 2 ? "" : " (CI ±" + format_number(i.half, digits) + std::string(unit) + ")";
}
std::string plus_t(const Interval& i, const MeanSd& spread) {
  if (i.seeds == 0) return "-";
  return "+" + format_number(i.mean, 3) + "t ± " + format_number(spread.sd, 3) + "t" + ci(i, 3, "t");
}
std::string plus_t(std::pair<double, double> m) {
  return "+" + format_number(m.first, 2) + "t ± " + format_number(m.second, 2) + "t";
}
std::string seconds(const Interval& i, int digits) {
  return i.seeds == 0 ? "-" : format_number(i.mean, digits) + ci(i, digits);
}
std::string seconds(const Interval& i, const MeanSd& spread) {
  return i.seeds == 0 ? "-" : format_number(i.mean, 1) + " ± " + format_number(spread.sd, 1) + ci(i, 1);
}
// A share of a group: "8/10 (80 %)" from one seed, "80 % (CI ±5 %)" over several.
std::string share(const Interval& i, std::size_t scenarios) {
  if (i.seeds == 0) return "-";
  const std::string percent = format_number(100 * i.mean, 0) + " %";
  if (i.seeds > 1) return percent + ci({100 * i.mean, 100 * i.half, i.seeds}, 0, " %");
  return format_number(i.mean * static_cast<double>(scenarios), 0) + "/" + std::to_string(scenarios) + " (" + percent + ")";
}
std::string count(const Interval& i) { return i.seeds == 0 ? "-" : format_number(i.mean, 1) + ci(i, 1); }

std::string seed_range(const EvalOptions& o) {
  const std::size_t n = std::max<std::size_t>(1, o.seeds);
  return n == 1 ? "seed " + std::to_string(o.seed)
                : "seeds " + std::to_string(o.seed) + " to " + std::to_string(o.seed + n - 1);
}

std::string delay_text(const execute::ReviewDelay& d) {
  return "lognormal, median " + format_number(d.median_s) + " s, sigma " + format_number(d.sigma) + ", capped at " +
         format_number(d.cap_s) + " s";
}

std::string per_category(const std::map<Category, std::pair<double, double>>& m) {
  std::string out;
  for (Category c : categories)
    if (m.contains(c)) out += (out.empty() ? "" : ", ") + std::string(model::to_string(c)) + " " + plus_t(m.at(c));
  return out;
}

using Pick = std::function<bool(const ScenarioOutcome&)>;

GroupFigures group_figures(const SplitEvaluation& split, const Pick& pick) {
  GroupFigures g;
  std::vector<double> accepted, measured, simulated, gen, gen_human, wait_human, made, made_human, p90;
  std::vector<double> all_gen, all_gen_human, all_made, all_made_human;
  std::map<std::string, std::vector<double>> routes, scored;
  auto mean = [](const std::vector<double>& xs) { return mean_sd(xs).mean; };
  auto push_mean = [&](std::vector<double>& to, const std::vector<double>& xs) {
    if (!xs.empty()) to.push_back(mean(xs));
  };
  for (const Evaluation& run : split.runs) {
    std::vector<const ScenarioOutcome*> group;
    for (const auto& o : run.outcomes)
      if (pick(o)) group.push_back(&o);
    if (group.empty()) continue;
    g.scenarios = std::max(g.scenarios, group.size());
    const double n = static_cast<double>(group.size());
    std::vector<double> ok, m, s, t, th, w, ms, msh, p;
    std::map<std::string, double> by_route, by_label;
    for (const auto* o : group) {
      ok.push_back(o->success() ? 1 : 0);
      ++by_route[std::string(route_name(*o))];
      for (const auto& [label, attempt] : o->scored) by_label[label] += attempt.success ? 1 : 0;
      if (!o->route) continue;
      m.push_back(o->t_measured);
      s.push_back(o->t_simulated());
      t.push_back(o->t_gen / run.nominal);
      th.push_back(o->t_gen_human / run.nominal);
      w.push_back(o->t_wait_human);
      ms.push_back(o->makespan);
      if (o->makespan_human > 0) msh.push_back(o->makespan_human);
      if (o->spread.samples > 0) p.push_back(o->spread.p90);
    }
    accepted.push_back(mean(ok));
    for (std::string_view r : route_names()) routes[std::string(r)].push_back(by_route[std::string(r)]);
    for (const auto& label : run.scored) scored[label].push_back(by_label[label] / n);
    push_mean(measured, m), push_mean(simulated, s), push_mean(gen, t), push_mean(gen_human, th);
    push_mean(wait_human, w), push_mean(made, ms), push_mean(made_human, msh), push_mean(p90, p);
    all_gen.insert(all_gen.end(), t.begin(), t.end());
    all_gen_human.insert(all_gen_human.end(), th.begin(), th.end());
    all_made.insert(all_made.end(), ms.begin(), ms.end());
    all_made_human.insert(all_made_human.end(), msh.begin(), msh.end());
  }
  g.accepted = interval_of(accepted);
  for (const auto& [r, v] : routes) g.routes[r] = interval_of(v);
  for (const auto& [label, v] : scored) g.scored[label] = interval_of(v);
  g.t_measured = interval_of(measured);
  g.t_simulated = interval_of(simulated);
  g.t_gen = interval_of(gen);
  g.t_gen_human = interval_of(gen_human);
  g.t_wait_human = interval_of(wait_human);
  g.makespan = interval_of(made);
  g.makespan_human = interval_of(made_human);
  g.p90 = interval_of(p90);
  g.t_gen_spread = mean_sd(all_gen);
  g.t_gen_human_spread = mean_sd(all_gen_human);
  g.makespan_spread = mean_sd(all_made);
  g.makespan_human_spread = mean_sd(all_made_human);
  return g;
}

// The table's rows: each category of the split, the scenarios without a seed together, and the seeded ones.
struct Row {
  std::string name;
  const GroupFigures* figures;
};
std::vector<Row> rows_of(const SplitFigures& f) {
  std::vector<Row> rows;
  for (Category c : categories)
    if (f.categories.contains(c)) rows.push_back({std::string(model::to_string(c)), &f.categories.at(c)});
  rows.push_back({"all without a seed", &f.unseeded});
  if (f.seeded.scenarios > 0) rows.push_back({"seeded (own seed withheld)", &f.seeded});
  return rows;
}

const std::vector<std::string>& labels_of(const SplitEvaluation& split) {
  static const std::vector<std::string> none;
  return split.runs.empty() ? none : split.runs.front().scored;
}

Table success_table(const SplitEvaluation& split, const SplitFigures& f) {
  Table t{{"scenarios", "count", "accepted", "from the repository", "generated", "by instruction", "failed"}};
  for (const auto& label : labels_of(split)) t[0].push_back(label + " alone");
  for (const auto& [name, x] : rows_of(f)) {
    std::vector<std::string> row{name, std::to_string(x->scenarios), share(x->accepted, x->scenarios)};
    for (std::string_view r : route_names())
      row.push_back(x->routes.contains(std::string(r)) ? count(x->routes.at(std::string(r))) : "-");
    for (const auto& label : labels_of(split))
      row.push_back(x->scored.contains(label) ? share(x->scored.at(label), x->scenarios) : "-");
    t.push_back(std::move(row));
  }
  return t;
}

Table t_gen_table(const SplitFigures& f, const HumanModel& human) {
  Table t{{"scenarios", "mend measured (s)", "mend simulated (s)", "mend t_gen", "human model: waiting (s)",
           "human model: programming", "the paper's LLM", "the paper's human"}};
  for (const auto& [name, x] : rows_of(f)) {
    const auto category = model::parse_category(name);
    t.push_back({name, seconds(x->t_measured, 3), seconds(x->t_simulated, 1), plus_t(x->t_gen, x->t_gen_spread),
                 seconds(x->t_wait_human, 1), plus_t(x->t_gen_human, x->t_gen_human_spread),
                 category ? plus_t(paper_llm_t_gen().at(*category)) : "-",
                 category ? plus_t(human.programming.at(*category)) : "-"});
  }
  return t;
}

Table makespan_table(const SplitEvaluation& split, const SplitFigures& f) {
  Table t{{"scenarios", "mend t' (s)", "human t' (s)", "mend over t", "human over t", "recovered plans' P90 (s)"}};
  const double nominal = split.runs.empty() ? 0 : split.runs.front().nominal;
  auto over = [&](const Interval& m) {
    return m.seeds == 0 || nominal <= 0 ? "-" : "+" + format_number(100 * (m.mean - nominal) / nominal, 1) + " %";
  };
  for (const auto& [name, x] : rows_of(f))
    t.push_back({name, seconds(x->makespan, x->makespan_spread), seconds(x->makespan_human, x->makespan_human_spread),
                 over(x->makespan), over(x->makespan_human), seconds(x->p90, 1)});
  return t;
}

Table case_table(const Evaluation& e) {
  Table t{{"what", "nodes", "makespan (s)", "over nominal", "source"}};
  if (const auto* o = case_study(e))
    t.push_back({"mend on this suite's cell: " + o->name + " at its detection time" +
                     (o->seeded ? " (its own seed withheld)" : ""),
                 !o->route ? "-" : std::to_string(o->nodes()) + " (" + std::to_string(o->parents) + " parents, " +
                     std::to_string(o->undo) + " undo, " + std::to_string(o->redo) + " redo, " +
                     std::to_string(o->recovery) + " recovery)",
                 o->route ? format_number(o->makespan, 1) : "-",
                 o->route ? "+" + format_number(100 * (o->makespan - e.nominal) / e.nominal, 1) + " %" : "-",
                 "this run, seed " + std::to_string(e.seed) + (o->route ? "" : ": not handled")});
  for (const auto& r : e.references)
    t.push_back({r.what, format_number(r.nodes), format_number(r.makespan),
                 "+" + format_number(r.increase_percent) + " %", r.source});
  return t;
}

Table llm_answers_table(const Evaluation& e) {
  Table t{{"generator", "scenarios asked", "first answer valid", "valid after repair rounds"}};
  for (const auto& label : e.scored) {
    std::size_t asked = 0, first = 0, repaired = 0;
    for (const auto& o : e.outcomes) {
      const auto a = o.scored.find(label);
      if (a == o.scored.end() || !a->second.first_answer_valid) continue;
      ++asked;
      first += *a->second.first_answer_valid ? 1 : 0;
      repaired += a->second.valid_after_repair.value_or(false) ? 1 : 0;
    }
    if (asked == 0) continue;
    t.push_back({label, std::to_string(asked), share({static_cast<double>(first) / asked, 0, 1}, asked),
                 share({static_cast<double>(repaired) / asked, 0, 1}, asked)});
  }
  if (t.size() == 1) t.clear();
  return t;
}

// The splits side by side: one row per headline figure, one column per split.
Table splits_table(const std::vector<SplitEvaluation>& splits, const std::vector<SplitSummary>& summaries) {
  Table t{{"figure"}};
  for (const auto& s : splits) t[0].push_back(s.split + (s.runs.empty() ? "" : " (" + s.runs.front().suite + ")"));
  std::vector<std::string> labels;
  for (const auto& s : splits)
    for (const auto& label : labels_of(s))
      if (std::ranges::find(labels, label) == labels.end()) labels.push_back(label);
  using Cell = std::function<std::string(const SplitFigures&)>;
  std::vector<std::pair<std::string, Cell>> rows{
      {"scenarios without / with a seed of their own",
       [](const SplitFigures& f) { return std::to_string(f.unseeded.scenarios) + " / " + std::to_string(f.seeded.scenarios); }},
      {"accepted, without a seed", [](const SplitFigures& f) { return share(f.unseeded.accepted, f.unseeded.scenarios); }},
      {"accepted, seeded (own seed withheld)",
       [](const SplitFigures& f) { return share(f.seeded.accepted, f.seeded.scenarios); }}};
  for (const auto& label : labels)
    rows.emplace_back(label + " alone, without a seed", [label](const SplitFigures& f) {
      return f.unseeded.scored.contains(label) ? share(f.unseeded.scored.at(label), f.unseeded.scenarios) : "-";
    });
  rows.emplace_back("mend t_gen measured (s)", [](const SplitFigures& f) { return seconds(f.unseeded.t_measured, 3); });
  rows.emplace_back("mend t_gen simulated (s)", [](const SplitFigures& f) { return seconds(f.unseeded.t_simulated, 1); });
  rows.emplace_back("mend t_gen", [](const SplitFigures& f) { return plus_t(f.unseeded.t_gen, f.unseeded.t_gen_spread); });
  rows.emplace_back("human model t_gen (programming)",
                    [](const SplitFigures& f) { return plus_t(f.unseeded.t_gen_human, f.unseeded.t_gen_human_spread); });
  rows.emplace_back("mend t' (s)", [](const SplitFigures& f) { return seconds(f.unseeded.makespan, f.unseeded.makespan_spread); });
  rows.emplace_back("human t' (s)",
                    [](const SplitFigures& f) { return seconds(f.unseeded.makespan_human, f.unseeded.makespan_human_spread); });
  for (const auto& [name, cell] : rows) {
    std::vector<std::string> row{name};
    for (const auto& s : summaries) row.push_back(cell(s.figures));
    t.push_back(std::move(row));
  }
  return t;
}

std::vector<std::string> split_notes(const SplitEvaluation& split, const EvalOptions& options) {
  if (split.runs.empty()) return {split.split + ": no run"};
  const Evaluation& first = split.runs.front();
  std::vector<std::string> notes{
      split.split + ": " + std::to_string(first.outcomes.size()) + " scenarios of '" + first.suite + "' on " +
      split.cell + "; the seed set holds " + std::to_string(split.seed_procedures) +
      " approved procedures, each scenario's repository all but its own; nominal makespan t = " +
      format_number(first.nominal, 1) + " s; " + seed_range(options) + (options.sample_durations ? ", sampled durations" : ", mean durations")};
  if (split.interrupted())
    notes.push_back("interrupted: " + std::to_string(split.runs.size()) + " run(s), the last one with only the scenarios shown");
  return notes;
}

std::vector<std::string> general_notes(const EvalOptions& options) {
  std::vector<std::string> notes{
      "a procedure is accepted when it has every property the scenario states (checked by code), its recovery "
      "undoes and redoes as expected, and the run ends sound; a generator's own success counts its candidates "
      "alone, before any instruction",
      "leave-one-out: a scenario's own seed is withheld from its repository, so it is never its example nor its "
      "answer; the rows per category count the scenarios without a seed of their own, the seeded ones have a row "
      "of their own",
      "t_gen = measured + simulated: measured is the wall time of mend's own work on this machine (retrieval, "
      "generation, checks, re-planning; the suite reviewer's judging is not counted), simulated the delays of the "
      "settings below (reviews; the expert's availability and writing when an instruction was needed)"};
  if (std::max<std::size_t>(1, options.seeds) > 1)
    notes.push_back("each figure is the mean over " + std::to_string(options.seeds) +
                    " seeds of its per-seed value; CI ±h is the half-width of the 95 % interval of that mean "
                    "(Student's t over the seeds, n - 1 degrees of freedom); a ± without CI is the standard "
                    "deviation over the scenarios of every seed, as the paper's Table I gives it");
  else
    notes.push_back("one seed, so no interval over seeds (--seeds 10 gives 95 % intervals); a ± is the standard "
                    "deviation over scenarios, as the paper's Table I gives it");
  return notes;
}

}  // namespace

const std::map<Category, std::pair<double, double>>& paper_llm_t_gen() {
  static const std::map<Category, std::pair<double, double>> table{{Category::agent, {0.01, 0.01}},
                                                                   {Category::task, {0.02, 0.03}},
                                                                   {Category::motion, {0.03, 0.04}},
                                                                   {Category::part, {0.03, 0.03}},
                                                                   {Category::misc, {0.05, 0.04}}};
  return table;
}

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

double t_quantile_975(std::size_t df) {
  static constexpr std::array<double, 30> table{12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                                                2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
                                                2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  if (df == 0) return 0;
  if (df <= table.size()) return table[df - 1];
  return 1.960 + 2.4 / static_cast<double>(df);  // within 0.002 of the quantile beyond 30 degrees of freedom
}

Interval interval_of(const std::vector<double>& per_seed) {
  const MeanSd m = mean_sd(per_seed);
  Interval i{.mean = m.mean, .half = 0, .seeds = m.n};
  if (m.n > 1) i.half = t_quantile_975(m.n - 1) * m.sd / std::sqrt(static_cast<double>(m.n));
  return i;
}

SplitFigures figures_of(const SplitEvaluation& split) {
  SplitFigures f;
  for (const auto& run : split.runs)
    for (const auto& o : run.outcomes) f.categories.try_emplace(o.category);
  for (auto& [c, g] : f.categories)
    g = group_figures(split, [c](const ScenarioOutcome& o) { return o.category == c && !o.seeded; });
  f.unseeded = group_figures(split, [](const ScenarioOutcome& o) { return !o.seeded; });
  f.seeded = group_figures(split, [](const ScenarioOutcome& o) { return o.seeded; });
  return f;
}

const ScenarioOutcome* case_study(const Evaluation& e) {
  for (const auto& o : e.outcomes)
    if (o.name == e.case_study) return &o;
  return nullptr;
}

std::vector<std::string> settings_text(const EvalOptions& o) {
  return {
      "runs: " + seed_range(o) + " per split, " + (o.sample_durations ? "sampled" : "mean") + " durations, " +
          std::to_string(o.samples) + " sampled runs per recovered plan for its spread, k = " + std::to_string(o.k) +
          " examples per request, planner time limit " + format_number(o.time_limit_s) + " s per plan",
      "review of each candidate (simulated): " + delay_text(o.review) + " (this project's choice)",
      "availability of every human called in, the expert who writes an instruction and the human programmer "
      "(simulated): " + delay_text(o.human.availability) +
          " (the paper's Fig. 10 gives the lognormal form and the 10-minute cap; the median and sigma are this "
          "project's choice)",
      "the expert's writing of an instruction, after its availability delay (simulated): " + delay_text(o.instruction) +
          " (this project's choice)",
      "the human programmer's programming time as a share of t, normal cut at 0: " + per_category(o.human.programming) +
          " (the paper's Table I, human column)",
      "shown for comparison, not measured here: the paper's Table I, LLM column: " + per_category(paper_llm_t_gen())};
}

Summary summarise(const std::vector<SplitEvaluation>& splits, const EvalOptions& options) {
  Summary s;
  s.notes = general_notes(options);
  s.settings = settings_text(options);
  for (const auto& split : splits) {
    SplitSummary x{.split = split.split, .figures = figures_of(split), .notes = split_notes(split, options)};
    x.success = success_table(split, x.figures);
    x.t_gen = t_gen_table(x.figures, options.human);
    x.makespan = makespan_table(split, x.figures);
    if (!split.runs.empty()) x.case_table = case_table(split.runs.front());
    if (!split.runs.empty()) x.llm_answers = llm_answers_table(split.runs.front());
    s.per_split.push_back(std::move(x));
  }
  s.splits = splits_table(splits, s.per_split);
  return s;
}

}  // namespace mend::evaluate
