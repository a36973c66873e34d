#pragma once
// The paper's evaluation on a suite (docs/eval.md, paper Section VII). Each scenario runs the cell from the
// start through its one contingency, in a repository that holds only the suite's seed procedures (what a
// scenario stores is rolled back after it). The pipeline answers: the approved seed written for that very
// contingency, else the generator's candidates, which a reviewer approves only when they have the scenario's
// properties; when every candidate is rejected, the expert writes the scenario's instruction and the
// instruction reader answers. Measured per scenario: whether each scored generator's own candidates had the
// properties (success, Fig. 9), t_gen (Table I) and the new makespan t' (Fig. 10) against a human programmer
// who writes the same recovery, the spread of the recovered plan under sampled durations, and the trace's
// soundness.
#include <mend/execute/executor.hpp>
#include <mend/execute/pipeline.hpp>
#include <mend/generate/generator.hpp>
#include <mend/model/suite.hpp>
#include <mend/repository/repository.hpp>

#include <atomic>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace mend::evaluate {

// The human programmer the paper compares with.
struct HumanModel {
  // Programming time per category as a fraction of the nominal makespan t, mean and standard deviation of a
  // normal distribution cut at 0: the paper's Table I, human column.
  std::map<model::Category, std::pair<double, double>> programming{{model::Category::agent, {0.10, 0.03}},
                                                                   {model::Category::task, {0.10, 0.03}},
                                                                   {model::Category::motion, {0.12, 0.03}},
                                                                   {model::Category::part, {0.12, 0.03}},
                                                                   {model::Category::misc, {0.08, 0.02}}};
  // How long until a programmer is free: lognormal capped at 10 minutes, the form and cap of the paper's
  // Fig. 10; the median and spread are this project's choice, the paper states neither.
  execute::ReviewDelay availability{120, 0.75, 600};
};

struct EvalOptions {
  std::uint64_t seed = 1;
  bool sample_durations = false;  // false: every task takes its mean, so detection times match the suite's
  std::size_t samples = 1000;     // runs per plan for the makespan spread (0: none)
  double time_limit_s = 10;       // per plan
  std::size_t k = 3;              // examples retrieved per request
  execute::ReviewDelay review{30, 0.5, 600};       // the reviewer of mend's procedures
  execute::ReviewDelay instruction{60, 0.5, 600};  // the expert writing an instruction after a rejection
  HumanModel human;
  procedure::ValidateOptions validate;
  const std::atomic<bool>* cancel = nullptr;
  // Called after each scenario with its index (from 0) and the number of scenarios.
  std::function<void(std::size_t index, std::size_t count, const std::string& name)> progress;
};

struct Generators {
  const generate::Generator* main = nullptr;                // the pipeline's generator
  const generate::Generator* instruction_reader = nullptr;  // reads the expert's instruction
  // Scored for success (Fig. 9), each with its label ("case-based", "llm-code", "llm-tree").
  std::vector<std::pair<std::string, const generate::Generator*>> scored;
};

struct FirstAttempt {
  bool success = false;
  std::string why;  // the finding, or what the generator said, when not a success
  // For a generator that asked a model (it made attempts): whether its first answer held a valid procedure,
  // and whether any answer did once the repair rounds were used. Empty for offline generators.
  std::optional<bool> first_answer_valid, valid_after_repair;
};

struct ScenarioOutcome {
  std::string name;
  model::Category category = model::Category::misc;
  bool seeded = false;
  std::optional<execute::ApprovalRoute> route;  // none: the contingency was not handled (failed)
  std::string origin;  // where the procedure came from, as the pipeline says
  std::vector<std::string> findings;  // why the recovery is not acceptable; empty for a success
  std::map<std::string, FirstAttempt> scored;  // by generator label
  double t_gen = 0;        // seconds until mend had an accepted procedure
  double t_gen_human = 0;  // the human programmer's programming time
  double t_wait_human = 0; // the human's availability delay
  double makespan = 0;        // t' with mend's procedure and delay
  double makespan_human = 0;  // t' with the same recovery programmed by the human
  std::size_t parents = 0, undo = 0, redo = 0, recovery = 0;
  execute::Distribution spread;  // the recovered plan under sampled durations
  std::optional<execute::HandledContingency> handled;
  [[nodiscard]] bool success() const { return route && findings.empty(); }
  [[nodiscard]] std::size_t nodes() const { return parents + undo + redo + recovery; }
};

// The route's name (execute::to_string), or `not_handled` for a contingency that was not handled.
inline constexpr std::string_view not_handled = "failed";
[[nodiscard]] std::string_view route_name(const ScenarioOutcome& outcome);

struct Evaluation {
  std::string suite;
  double nominal = 0;  // t, the nominal makespan with mean durations
  execute::Distribution nominal_spread;
  execute::PlanSnapshot nominal_plan;
  std::vector<std::string> scored;  // generator labels, in order
  std::vector<ScenarioOutcome> outcomes;
  std::string case_study;
  std::vector<model::Reference> references;
  bool interrupted = false;
};

// Stores each seed procedure of the suite as approved (reviewer "seed set"). Errors name the file.
std::expected<std::size_t, model::Error> seed_repository(repository::Repository& repo, const model::Suite& suite,
                                                         const model::Cell& cell,
                                                         const procedure::ValidateOptions& validate);

// Runs every scenario. `repo` holds the seeds; it is left as it was. Errors are for input that cannot run at
// all (the nominal plan fails, the repository cannot be read).
[[nodiscard]] std::expected<Evaluation, model::Error> evaluate(const model::Suite& suite, const model::Cell& cell,
                                                               repository::Repository& repo,
                                                               const Generators& generators,
                                                               const EvalOptions& options);

}  // namespace mend::evaluate
