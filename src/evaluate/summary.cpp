#include <mend/evaluate/summary.hpp>

#include <mend/model/number.hpp>

#include <cmath>

namespace mend::evaluate {
namespace {

using model::Category;
using model::format_number;

std::string plus_t(const MeanSd& m) { return "+" + format_number(m.mean, 3) + "t ± " + format_number(m.sd, 3) + "t"; }
std::string plus_t(std::pair<double, double> m) {
  return "+" + format_number(m.first, 2) + "t ± " + format_number(m.second, 2) + "t";
}
std::string percent(std::size_t part, std::size_t whole) {
  return whole == 0 ? "-" : format_number(100.0 * static_cast<double>(part) / static_cast<double>(whole), 0) + " %";
}

Table success_table(const Evaluation& e, const std::map<Category, CategoryFigures>& f) {
  Table t{{"category", "scenarios", "accepted", "from the repository", "generated", "by instruction", "failed"}};
  for (const auto& label : e.scored) t[0].push_back(label + " alone");
  for (Category c : categories) {
    if (!f.contains(c)) continue;
    const auto& x = f.at(c);
    auto route = [&](std::string_view r) {
      const auto n = x.routes.find(std::string(r));
      return n == x.routes.end() ? std::string("0") : std::to_string(n->second);
    };
    std::vector<std::string> row{std::string(model::to_string(c)), std::to_string(x.scenarios),
                                 std::to_string(x.successes) + " (" + percent(x.successes, x.scenarios) + ")",
                                 route(execute::to_string(execute::ApprovalRoute::repository)),
                                 route(execute::to_string(execute::ApprovalRoute::generated)),
                                 route(execute::to_string(execute::ApprovalRoute::instruction)),
                                 route(not_handled)};
    for (const auto& label : e.scored) {
      const std::size_t n = x.scored.contains(label) ? x.scored.at(label) : 0;
      row.push_back(std::to_string(n) + "/" + std::to_string(x.scenarios) + " (" + percent(n, x.scenarios) + ")");
    }
    t.push_back(std::move(row));
  }
  return t;
}

Table t_gen_table(const std::map<Category, CategoryFigures>& f, const HumanModel& human) {
  Table t{{"category", "mend t_gen", "human model t_gen", "paper: LLM", "paper: human"}};
  for (Category c : categories) {
    if (!f.contains(c)) continue;
    const auto& x = f.at(c);
    t.push_back({std::string(model::to_string(c)), plus_t(x.t_gen), plus_t(x.t_gen_human),
                 plus_t(paper_llm_t_gen().at(c)), plus_t(human.programming.at(c))});
  }
  return t;
}

Table makespan_table(const Evaluation& e, const std::map<Category, CategoryFigures>& f) {
  Table t{{"category", "mend t' (s)", "human t' (s)", "mend over t", "human over t", "recovered plans' P90 (s)"}};
  auto over = [&](const MeanSd& m) {
    return m.n == 0 ? "-" : "+" + format_number(100 * (m.mean - e.nominal) / e.nominal, 1) + " %";
  };
  for (Category c : categories) {
    if (!f.contains(c)) continue;
    const auto& x = f.at(c);
    t.push_back({std::string(model::to_string(c)),
                 format_number(x.makespan.mean, 1) + " ± " + format_number(x.makespan.sd, 1),
                 format_number(x.makespan_human.mean, 1) + " ± " + format_number(x.makespan_human.sd, 1),
                 over(x.makespan), over(x.makespan_human), x.p90.n ? format_number(x.p90.mean, 1) : "-"});
  }
  return t;
}

Table case_table(const Evaluation& e) {
  Table t{{"what", "nodes", "makespan (s)", "over nominal", "source"}};
  if (const auto* o = case_study(e))
    t.push_back({"mend on this suite's cell: " + o->name + " at its detection time",
                 std::to_string(o->nodes()) + " (" + std::to_string(o->parents) + " parents, " +
                     std::to_string(o->undo) + " undo, " + std::to_string(o->redo) + " redo, " +
                     std::to_string(o->recovery) + " recovery)",
                 format_number(o->makespan, 1),
                 "+" + format_number(100 * (o->makespan - e.nominal) / e.nominal, 1) + " %", "this run"});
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
    t.push_back({label, std::to_string(asked), std::to_string(first) + " (" + percent(first, asked) + ")",
                 std::to_string(repaired) + " (" + percent(repaired, asked) + ")"});
  }
  if (t.size() == 1) t.clear();
  return t;
}

std::vector<std::string> notes_of(const Evaluation& e, const SummaryContext& context) {
  const EvalOptions& options = *context.options;
  std::vector<std::string> notes{
      std::to_string(e.outcomes.size()) + " scenarios on " + context.cell + "; the repository starts with " +
          std::to_string(context.seeded) + " approved seed procedures; nominal makespan t = " + format_number(e.nominal, 1) + " s; seed " +
          std::to_string(options.seed) + (options.sample_durations ? ", sampled durations" : ", mean durations"),
      "a procedure is accepted when it has every property the scenario states (checked by code), its recovery "
      "undoes and redoes as expected, and the run ends sound; a generator's own success counts its candidates "
      "alone, before any instruction"};
  if (e.interrupted) notes.push_back("interrupted: only the scenarios shown were run");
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

std::map<Category, CategoryFigures> figures_of(const Evaluation& e) {
  std::map<Category, CategoryFigures> out;
  std::map<Category, std::vector<double>> gen, gen_human, made, made_human, p90;
  for (const auto& o : e.outcomes) {
    auto& f = out[o.category];
    ++f.scenarios;
    f.seeded += o.seeded ? 1 : 0;
    f.successes += o.success() ? 1 : 0;
    ++f.routes[std::string(route_name(o))];
    for (const auto& [label, attempt] : o.scored) f.scored[label] += attempt.success ? 1 : 0;
    if (!o.route) continue;
    gen[o.category].push_back(o.t_gen / e.nominal);
    gen_human[o.category].push_back(o.t_gen_human / e.nominal);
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

const ScenarioOutcome* case_study(const Evaluation& e) {
  for (const auto& o : e.outcomes)
    if (o.name == e.case_study) return &o;
  return nullptr;
}

std::string human_model_text(const HumanModel& h) {
  return "human programmer model: programming time per category from the paper's Table I (human column; agent and "
         "task 0.10t ± 0.03t, motion and part 0.12t ± 0.03t, misc 0.08t ± 0.02t; normal, cut at 0), after an "
         "availability delay, lognormal with median " +
         format_number(h.availability.median_s) + " s and sigma " + format_number(h.availability.sigma) +
         ", capped at " + format_number(h.availability.cap_s) +
         " s (the paper's Fig. 10 gives the form and the 10-minute cap; the median and sigma are ours)";
}

Summary summarise(const Evaluation& e, const SummaryContext& context) {
  Summary s;
  s.figures = figures_of(e);
  s.notes = notes_of(e, context);
  s.success = success_table(e, s.figures);
  s.t_gen = t_gen_table(s.figures, context.options->human);
  s.makespan = makespan_table(e, s.figures);
  s.case_table = case_table(e);
  s.llm_answers = llm_answers_table(e);
  s.human_model = human_model_text(context.options->human);
  return s;
}

}  // namespace mend::evaluate
