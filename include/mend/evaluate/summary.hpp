#pragma once
// The evaluation's figures and tables (docs/eval.md): per category the successes and routes, each scored
// generator's own successes, t_gen and t' as mean ± sd against the human model and the paper's Table I, and
// the case study next to the published figures. Computed once, for every front end and output (the
// terminal's tables, the JSON, the report page).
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

// Every figure of one category.
struct CategoryFigures {
  std::size_t scenarios = 0, seeded = 0, successes = 0;
  std::map<std::string, std::size_t> routes;  // by route_name()
  std::map<std::string, std::size_t> scored;  // first-attempt successes by generator label
  MeanSd t_gen, t_gen_human;                  // as fractions of the nominal makespan t
  MeanSd makespan, makespan_human, p90;       // seconds
};

[[nodiscard]] std::map<model::Category, CategoryFigures> figures_of(const Evaluation& evaluation);

// A table as rows of cells, the first row the header.
using Table = std::vector<std::vector<std::string>>;

// The outcome of the suite's case study, or null when the suite names none that ran.
[[nodiscard]] const ScenarioOutcome* case_study(const Evaluation& evaluation);

// The human model in one sentence, with where each figure comes from.
[[nodiscard]] std::string human_model_text(const HumanModel& human);

// What a summary needs beyond the evaluation.
struct SummaryContext {
  std::string cell;         // the suite's cell, by name
  std::size_t seeded = 0;   // seed procedures stored (seed_repository)
  const EvalOptions* options = nullptr;
};

struct Summary {
  std::map<model::Category, CategoryFigures> figures;
  // The run in a sentence, what "accepted" means, and whether it was interrupted.
  std::vector<std::string> notes;
  Table success;     // paper Fig. 9
  Table t_gen;       // paper Table I
  Table makespan;    // paper Fig. 10
  Table case_table;  // paper Section VII-E
  // Per scored generator that asked a model: how often its first answer held a valid procedure, and how often
  // one did after the repair rounds. Empty when no scored generator asked a model.
  Table llm_answers;
  std::string human_model;
};

[[nodiscard]] Summary summarise(const Evaluation& evaluation, const SummaryContext& context);

}  // namespace mend::evaluate
