#pragma once
// The evaluation's figures and tables (docs/eval.md), per split: per category of the scenarios without a
// seed of their own, and apart for the seeded ones (their seed withheld), the successes and routes, each
// scored generator's own successes, t_gen (its measured wall time and simulated delays apart) and t' against
// the human model and the paper's Table I, and the case study next to the published figures. Over several
// seeds each figure is the mean of its per-seed values with a 95 % interval (Student's t over the seeds).
// Every setting the figures depend on is listed, the paper's constants marked as the paper's. Computed once,
// for every front end and output (the terminal's tables, the JSON, the report page).
#include <mend/evaluate/evaluation.hpp>

#include <array>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace mend::evaluate {

// The categories in the paper's order.
inline constexpr std::array<model::Category, 5> categories{model::Category::agent, model::Category::task,
                                                           model::Category::motion, model::Category::part,
                                                           model::Category::misc};

// The paper's Table I, LLM column: t_gen as a fraction of t, mean and sd.
[[nodiscard]] const std::map<model::Category, std::pair<double, double>>& paper_llm_t_gen();

struct MeanSd {
  double mean = 0, sd = 0;
  std::size_t n = 0;
};
// The sample's mean and standard deviation (n - 1); zeros when empty, sd 0 for one value.
[[nodiscard]] MeanSd mean_sd(const std::vector<double>& xs);

// The 0.975 quantile of Student's t with `df` degrees of freedom (df >= 1).
[[nodiscard]] double t_quantile_975(std::size_t df);

// A figure over seeds: the mean of its per-seed values and the half-width of the 95 % t-interval of that
// mean (0 with fewer than two seeds, when no interval can be given).
struct Interval {
  double mean = 0, half = 0;
  std::size_t seeds = 0;  // the seeds with a value (0: none, the figure is "-")
};
[[nodiscard]] Interval interval_of(const std::vector<double>& per_seed);

// Every figure of a group of scenarios (a category's, all of a split's, the seeded ones).
struct GroupFigures {
  std::size_t scenarios = 0;                  // per run
  Interval accepted;                          // share of the group accepted
  std::map<std::string, Interval> routes;     // scenarios per run by route_name()
  std::map<std::string, Interval> scored;     // share a generator's own candidates solved, by label
  Interval t_measured, t_simulated;           // seconds
  Interval t_gen, t_gen_human;                // as fractions of the nominal makespan t
  Interval t_wait_human;                      // seconds, the human programmer's availability delay
  MeanSd t_gen_spread, t_gen_human_spread;    // over the scenarios of every run, as the paper's ± (fractions of t)
  Interval makespan, makespan_human, p90;     // seconds
  MeanSd makespan_spread, makespan_human_spread;
};

// The figures of a split: per category over the scenarios without a seed of their own, all of those
// together, and the seeded scenarios together.
struct SplitFigures {
  std::map<model::Category, GroupFigures> categories;
  GroupFigures unseeded, seeded;
};
[[nodiscard]] SplitFigures figures_of(const SplitEvaluation& split);

// A table as rows of cells, the first row the header.
using Table = std::vector<std::vector<std::string>>;

// The first run's outcome of the suite's case study, or null when the suite names none that ran.
[[nodiscard]] const ScenarioOutcome* case_study(const Evaluation& evaluation);

// Every setting the figures depend on, one line each, with where each figure comes from.
[[nodiscard]] std::vector<std::string> settings_text(const EvalOptions& options);

struct SplitSummary {
  std::string split;
  SplitFigures figures;
  std::vector<std::string> notes;  // the split in a sentence, and whether it was interrupted
  Table success;     // paper Fig. 9
  Table t_gen;       // paper Table I
  Table makespan;    // paper Fig. 10
  Table case_table;  // paper Section VII-E
  // Per scored generator that asked a model: how often its first answer held a valid procedure, and how often
  // one did after the repair rounds (the first seed's run). Empty when no scored generator asked a model.
  Table llm_answers;
};

struct Summary {
  std::vector<std::string> notes;     // what "accepted" means, how the figures are formed
  std::vector<std::string> settings;  // settings_text()
  Table splits;                       // the splits side by side, one column each
  std::vector<SplitSummary> per_split;
};

[[nodiscard]] Summary summarise(const std::vector<SplitEvaluation>& splits, const EvalOptions& options);

}  // namespace mend::evaluate
