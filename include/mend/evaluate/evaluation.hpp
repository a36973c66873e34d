#pragma once
// The paper's evaluation on a suite (docs/eval.md, paper Section VII). Each scenario runs the cell from the
// start through its one contingency, in a repository that holds the suite's seed procedures except the
// scenario's own (leave-one-out: a seed written for that very contingency is never its example nor its
// answer; what a scenario stores is rolled back after it). The pipeline answers: an approved procedure
// written for this contingency, else the generator's candidates, which a reviewer approves only when they
// have the scenario's properties; when every candidate is rejected, the expert (after the same availability
// delay as the human programmer) writes the scenario's instruction and the instruction reader answers.
// Measured per scenario: whether each scored generator's own candidates had the properties (success,
// Fig. 9), t_gen (Table I, its measured wall time and its simulated delays apart) and the new makespan t'
// (Fig. 10) against a human programmer who writes the same recovery, the spread of the recovered plan under
// sampled durations, and the trace's soundness. A split runs its suite once per seed.
#include <mend/execute/executor.hpp>
#include <mend/execute/pipeline.hpp>
#include <mend/generate/generator.hpp>
#include <mend/model/suite.hpp>
#include <mend/repository/files.hpp>
#include <mend/repository/repository.hpp>

#include <atomic>
#include <filesystem>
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
  std::uint64_t seed = 1;   // the first seed
  std::size_t seeds = 1;    // runs of each split, with seeds seed, seed + 1, ...
  bool sample_durations = false;  // false: every task takes its mean, so detection times match the suite's
  std::size_t samples = 1000;     // runs per plan for the makespan spread (0: none)
  double time_limit_s = 10;       // per plan
  std::size_t k = 3;              // examples retrieved per request
  execute::ReviewDelay review{30, 0.5, 600};       // the reviewer of mend's procedures
  // The expert writing an instruction after every candidate was rejected; before writing, the expert waits
  // for availability as the human programmer does (human.availability).
  execute::ReviewDelay instruction{60, 0.5, 600};
  HumanModel human;
  procedure::ValidateOptions validate;
  const std::atomic<bool>* cancel = nullptr;
  // Called after each scenario with its index (from 0), the number of scenarios and the run's seed.
  std::function<void(std::size_t index, std::size_t count, const std::string& name, std::uint64_t seed)> progress;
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
  bool seeded = false;  // it has a seed of its own, withheld from its repository
  std::optional<execute::ApprovalRoute> route;  // none: the contingency was not handled (failed)
  std::string origin;  // where the procedure came from, as the pipeline says
  std::vector<std::string> findings;  // why the recovery is not acceptable; empty for a success
  std::map<std::string, FirstAttempt> scored;  // by generator label
  double t_gen = 0;        // seconds until mend had an accepted procedure: measured + simulated
  double t_measured = 0;   // the wall time of mend's own work (retrieval, generation, checks, re-planning)
  double t_review = 0;       // simulated: every review's delay
  double t_expert_wait = 0;  // simulated: the expert's availability delay, when the instruction was needed
  double t_writing = 0;      // simulated: the expert's writing of the instruction
  double t_gen_human = 0;  // the human programmer's programming time
  double t_wait_human = 0; // the human's availability delay
  double makespan = 0;        // t' with mend's procedure and delay
  double makespan_human = 0;  // t' with the same recovery programmed by the human
  std::size_t parents = 0, undo = 0, redo = 0, recovery = 0;
  execute::Distribution spread;  // the recovered plan under sampled durations
  std::optional<execute::HandledContingency> handled;
  [[nodiscard]] bool success() const { return route && findings.empty(); }
  [[nodiscard]] std::size_t nodes() const { return parents + undo + redo + recovery; }
  [[nodiscard]] double t_simulated() const { return t_review + t_expert_wait + t_writing; }
};

// The route's name (execute::to_string), or `not_handled` for a contingency that was not handled.
inline constexpr std::string_view not_handled = "failed";
[[nodiscard]] std::string_view route_name(const ScenarioOutcome& outcome);

// One run of a suite with one seed.
struct Evaluation {
  std::string suite;
  std::uint64_t seed = 1;
  double nominal = 0;  // t, the nominal makespan with mean durations
  execute::Distribution nominal_spread;
  execute::PlanSnapshot nominal_plan;
  std::vector<std::string> scored;  // generator labels, in order
  std::vector<ScenarioOutcome> outcomes;
  std::string case_study;
  std::vector<model::Reference> references;
  bool interrupted = false;
};

// How `mend eval` runs a scenario: the options of each of its runs, and its one event.
[[nodiscard]] execute::RunOptions run_options(const EvalOptions& options);
[[nodiscard]] model::Scenario scenario_of(const model::SuiteScenario& scenario);

// The suite's seed procedures, read once: the shared `seeds:` and each scenario's own, by file.
struct SeedSet {
  std::vector<std::pair<std::filesystem::path, std::vector<repository::FileProcedure>>> files;
  [[nodiscard]] std::size_t procedures() const;
};
[[nodiscard]] std::expected<SeedSet, model::Error> read_seeds(const model::Suite& suite);

// Stores each seed procedure as approved (reviewer "seed set"), except those of the file `except` (a
// scenario's own seed; empty: none). Errors name the file.
std::expected<std::size_t, model::Error> store_seeds(repository::Repository& repo, const SeedSet& seeds,
                                                     const model::Cell& cell,
                                                     const procedure::ValidateOptions& validate,
                                                     const std::filesystem::path& except = {});
// Reads the suite's seeds and stores every one of them.
std::expected<std::size_t, model::Error> seed_repository(repository::Repository& repo, const model::Suite& suite,
                                                         const model::Cell& cell,
                                                         const procedure::ValidateOptions& validate);

// Runs every scenario once, with options.seed. `repo` is left as it was; each scenario sees it with the
// seeds stored except its own. Errors are for input that cannot run at all (the nominal plan fails, the
// repository cannot be read, a seed does not validate).
[[nodiscard]] std::expected<Evaluation, model::Error> evaluate(const model::Suite& suite, const model::Cell& cell,
                                                               repository::Repository& repo, const SeedSet& seeds,
                                                               const Generators& generators,
                                                               const EvalOptions& options);

// A split of the evaluation (the suite's `split:`): its suite run once per seed, options.seeds runs from
// options.seed up. Interrupted: the runs done so far, the last one marked.
struct SplitEvaluation {
  std::string split;
  std::string cell;               // the suite's cell, by name
  std::size_t seed_procedures = 0;  // the seed set's size
  std::vector<Evaluation> runs;   // one per seed
  [[nodiscard]] bool interrupted() const { return !runs.empty() && runs.back().interrupted; }
};
[[nodiscard]] std::expected<SplitEvaluation, model::Error> evaluate_split(const model::Suite& suite,
                                                                          const model::Cell& cell,
                                                                          repository::Repository& repo,
                                                                          const Generators& generators,
                                                                          const EvalOptions& options);

}  // namespace mend::evaluate
