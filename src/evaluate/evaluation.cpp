#include <mend/contingency/recover.hpp>
#include <mend/evaluate/evaluation.hpp>
#include <mend/evaluate/judge.hpp>
#include <mend/execute/trace.hpp>
#include <mend/model/seed.hpp>
#include <mend/repository/examples.hpp>
#include <mend/repository/files.hpp>

#include <chrono>
#include <cmath>
#include <random>

namespace mend::evaluate {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// A seed of its own per scenario and purpose, so that scenarios do not depend on their order.
std::uint64_t seed_for(std::uint64_t seed, const std::string& name, std::string_view purpose) {
  return model::text_seed(seed, name + '\n' + std::string(purpose));
}

// Whether two paths name one file (a scenario's seed may also be listed among the shared seeds).
bool same_file(const std::filesystem::path& a, const std::filesystem::path& b) {
  std::error_code ignored;
  return std::filesystem::weakly_canonical(a, ignored) == std::filesystem::weakly_canonical(b, ignored);
}

double draw(const execute::ReviewDelay& d, std::mt19937_64& rng) {
  return std::min(d.cap_s, std::lognormal_distribution<double>(std::log(d.median_s), d.sigma)(rng));
}

// The best of a generator's valid candidates that has the scenario's properties, as a first-attempt score.
FirstAttempt score(const generate::Generator& generator, const generate::Request& request,
                   const model::SuiteScenario& scenario) {
  auto proposal = generator.generate(request);
  if (!proposal) return {false, proposal.error().message};
  FirstAttempt out;
  if (!proposal->attempts.empty()) {
    out.first_answer_valid = proposal->first_answer_valid();
    out.valid_after_repair = proposal->valid_at_round.has_value();
  }
  std::string why = proposal->candidates.empty() ? proposal->no_confident_reason : std::string();
  for (const auto& c : proposal->candidates) {
    if (!c.valid()) {
      if (why.empty()) why = "invalid: " + c.diagnostics.str();
      continue;
    }
    auto findings = judge_procedure(scenario, *request.cell, *request.state, c.procedure, request.validate);
    if (findings.empty()) {
      out.success = true;
      return out;
    }
    if (why.empty()) why = findings.front();
  }
  out.why = why.empty() ? "no candidate" : why;
  return out;
}

class ScenarioRun {
 public:
  ScenarioRun(const model::SuiteScenario& s, const model::Cell& cell, repository::Repository& repo,
              const Generators& generators, const EvalOptions& options, double nominal)
      : s_(s), cell_(cell), repo_(repo), generators_(generators), options_(options), nominal_(nominal) {}

  std::expected<ScenarioOutcome, model::Error> run() {
    out_.name = s_.name;
    out_.category = s_.contingency.category.value_or(model::Category::misc);
    out_.seeded = !s_.seed.empty();
    std::mt19937_64 review_rng(seed_for(options_.seed, s_.name, "review"));
    // The suite's reviewer approves a candidate only when it has the scenario's properties.
    const model::Cell* at_cell = nullptr;
    const model::ExecutionState* at_state = nullptr;
    double judging_s = 0;  // the suite reviewer's own wall time: it stands in for a person, not mend's work
    execute::Reviewer reviewer = [&](const generate::Candidate& c, const model::Contingency&) {
      const auto judging = Clock::now();
      const double delay = draw(options_.review, review_rng);
      out_.t_review += delay;
      // An automatic reviewer: an implausible candidate is rejected whatever its properties.
      auto findings = c.implausible;
      if (findings.empty()) findings = judge_procedure(s_, *at_cell, *at_state, c.procedure, options_.validate);
      judging_s += seconds_since(judging);
      return execute::Verdict{.approve = findings.empty(),
                              .reviewer = "suite reviewer",
                              .reason = findings.empty() ? "has the scenario's properties" : findings.front(),
                              .delay_s = delay,
                              .simulated = true};
    };
    execute::RepositoryPipeline pipeline(repo_, *generators_.main, *generators_.instruction_reader,
                                         {.k = options_.k,
                                          .reviewer = reviewer,
                                          .validate = options_.validate,
                                          .plan = run_options().recover.plan,
                                          .use = repository::Use::simulation});
    execute::Procure procure = [&](const model::Cell& c, const model::ExecutionState& state,
                                   const model::Contingency& contingency,
                                   const std::string&) -> std::expected<execute::Approval, model::Error> {
      at_cell = &c;
      at_state = &state;
      detected_cell_ = c;
      detected_state_ = state;
      // Each scored generator's own answer, before the pipeline stores anything this scenario could retrieve.
      auto request = pipeline.request(c, state, contingency, {});
      if (!request) return std::unexpected(request.error());
      for (const auto& [label, generator] : generators_.scored) out_.scored[label] = score(*generator, *request, s_);
      const auto started = Clock::now();
      auto approval = pipeline(c, state, contingency, {});
      if (!approval && !s_.instruction.empty()) {
        // Every candidate rejected: the expert is called, as the human programmer would be, writes the
        // instruction, and the instruction reader answers.
        std::mt19937_64 expert_rng(seed_for(options_.seed, s_.name, "expert"));
        out_.t_expert_wait = draw(options_.human.availability, expert_rng);
        out_.t_writing = draw(options_.instruction, expert_rng);
        approval = pipeline(c, state, contingency, s_.instruction);
      }
      if (!approval) return std::unexpected(approval.error());
      out_.route = approval->route;
      out_.origin = approval->origin;
      out_.t_measured = std::max(0.0, seconds_since(started) - judging_s);
      out_.t_gen = out_.t_measured + out_.t_simulated();
      approval->delay_s = out_.t_gen;
      return approval;
    };
    execute::TraceRecorder trace;
    auto result = execute::run(cell_, scenario(), procure, run_options(), {&trace});
    if (!result) return std::unexpected(result.error());
    if (result->handled.empty()) {
      out_.route.reset();
      out_.findings.push_back(result->stopped.empty() ? "the contingency was not handled" : result->stopped);
      return std::move(out_);
    }
    const execute::HandledContingency& h = result->handled.front();
    out_.parents = h.parents;
    out_.undo = h.undo;
    out_.redo = h.redo;
    out_.recovery = h.recovery;
    out_.makespan = result->makespan;
    if (out_.route == execute::ApprovalRoute::repository)  // applied without review: judged here
      for (auto& f : judge_procedure(s_, detected_cell_, detected_state_, h.procedures.front(), options_.validate))
        out_.findings.push_back("the stored procedure: " + f);
    if (result->complete)
      for (auto& f : judge_recovery(h, result->makespan)) out_.findings.push_back(std::move(f));
    for (auto& f : execute::check_run(*result, trace.events)) out_.findings.push_back("the run: " + f);
    human_run(h);
    if (options_.samples > 0) out_.spread = execute::makespan_distribution(h.after, options_.samples, options_.seed);
    out_.handled = h;
    return std::move(out_);
  }

 private:
  model::Scenario scenario() const { return scenario_of(s_); }
  execute::RunOptions run_options() const { return evaluate::run_options(options_); }

  // The same recovery, programmed by the human model: its availability delay, then its programming time.
  void human_run(const execute::HandledContingency& h) {
    std::mt19937_64 rng(seed_for(options_.seed, s_.name, "human"));
    out_.t_wait_human = draw(options_.human.availability, rng);
    const auto [mean, sd] = options_.human.programming.at(out_.category);
    out_.t_gen_human = std::max(0.0, std::normal_distribution<double>(mean * nominal_, sd * nominal_)(rng));
    const execute::Approval approval{h.procedures.front(), out_.t_wait_human + out_.t_gen_human, "human programmer"};
    execute::Procure human = [&](const model::Cell&, const model::ExecutionState&, const model::Contingency&,
                                 const std::string&) -> std::expected<execute::Approval, model::Error> { return approval; };
    auto result = execute::run(cell_, scenario(), human, run_options());
    if (result && result->complete) out_.makespan_human = result->makespan;
  }

  const model::SuiteScenario& s_;
  const model::Cell& cell_;
  repository::Repository& repo_;
  const Generators& generators_;
  const EvalOptions& options_;
  double nominal_;
  model::Cell detected_cell_;  // the cell and state the contingency was detected in
  model::ExecutionState detected_state_;
  ScenarioOutcome out_;
};

}  // namespace

execute::RunOptions run_options(const EvalOptions& options) {
  execute::RunOptions o;
  o.seed = options.seed;
  o.sample_durations = options.sample_durations;
  o.recover.plan.time_limit_s = options.time_limit_s;
  o.recover.plan.cancel = options.cancel;
  o.recover.validate = options.validate;
  return o;
}

model::Scenario scenario_of(const model::SuiteScenario& s) {
  return {.name = s.name, .events = {{.at = s.at, .contingencies = {s.contingency}}}};
}

std::size_t SeedSet::procedures() const {
  std::size_t n = 0;
  for (const auto& [file, procedures] : files) n += procedures.size();
  return n;
}

std::expected<SeedSet, model::Error> read_seeds(const model::Suite& suite) {
  std::vector<std::filesystem::path> files = suite.seeds;
  for (const auto& s : suite.scenarios)
    if (!s.seed.empty()) files.push_back(s.seed);
  SeedSet set;
  for (const auto& seed : files) {
    auto file = repository::read_procedure_file(seed.string());
    if (!file) return std::unexpected(file.error());
    set.files.emplace_back(seed, std::move(*file));
  }
  return set;
}

std::expected<std::size_t, model::Error> store_seeds(repository::Repository& repo, const SeedSet& seeds,
                                                     const model::Cell& cell,
                                                     const procedure::ValidateOptions& validate,
                                                     const std::filesystem::path& except) {
  std::size_t stored = 0;
  for (const auto& [seed, procedures] : seeds.files) {
    if (!except.empty() && same_file(seed, except)) continue;
    for (const auto& p : procedures) {
      auto id = repo.propose({p.procedure, cell.name, p.source.value_or(repository::Source::seed),
                              repository::signals(p.procedure.contingency, cell)});
      if (!id) return std::unexpected(id.error());
      auto ok = repo.approve(*id, {{"seed set", "an exemplary procedure of the suite", {}}, &cell, validate});
      if (!ok) {
        model::Error e = ok.error();
        e.message = seed.string() + ": " + e.message;
        return std::unexpected(std::move(e));
      }
      ++stored;
    }
  }
  return stored;
}

std::expected<std::size_t, model::Error> seed_repository(repository::Repository& repo, const model::Suite& suite,
                                                         const model::Cell& cell,
                                                         const procedure::ValidateOptions& validate) {
  auto seeds = read_seeds(suite);
  if (!seeds) return std::unexpected(seeds.error());
  return store_seeds(repo, *seeds, cell, validate);
}

std::expected<Evaluation, model::Error> evaluate(const model::Suite& suite, const model::Cell& cell,
                                                 repository::Repository& repo, const SeedSet& seeds,
                                                 const Generators& generators, const EvalOptions& options) {
  Evaluation e;
  e.suite = suite.name;
  e.seed = options.seed;
  e.case_study = suite.case_study;
  e.references = suite.references;
  for (const auto& [label, g] : generators.scored) e.scored.push_back(label);
  schedule::PlanOptions plan;
  plan.time_limit_s = options.time_limit_s;
  plan.cancel = options.cancel;
  auto nominal = contingency::plan_nominal(cell, plan);
  if (!nominal) return std::unexpected(nominal.error());
  e.nominal = nominal->schedule.makespan;
  e.nominal_plan = {cell, {}, nominal->schedule};
  if (options.samples > 0) e.nominal_spread = execute::makespan_distribution(e.nominal_plan, options.samples, options.seed);
  for (std::size_t i = 0; i < suite.scenarios.size(); ++i) {
    if (options.cancel && options.cancel->load()) {
      e.interrupted = true;
      break;
    }
    const model::SuiteScenario& scenario = suite.scenarios[i];
    std::optional<std::expected<ScenarioOutcome, model::Error>> outcome;
    // The seeds but the scenario's own, and what the scenario stores, are rolled back after it.
    auto kept = repo.transaction([&]() -> std::expected<void, model::Error> {
      if (auto stored = store_seeds(repo, seeds, cell, options.validate, scenario.seed); !stored)
        outcome = std::unexpected(stored.error());
      else
        outcome = ScenarioRun(scenario, cell, repo, generators, options, e.nominal).run();
      return std::unexpected(model::Error{"rolled back"});
    });
    if (!outcome) return std::unexpected(kept.error());  // the transaction could not even begin
    if (!*outcome) return std::unexpected(outcome->error());
    e.outcomes.push_back(std::move(**outcome));
    if (options.progress) options.progress(i, suite.scenarios.size(), scenario.name, options.seed);
  }
  return e;
}

std::expected<SplitEvaluation, model::Error> evaluate_split(const model::Suite& suite, const model::Cell& cell,
                                                            repository::Repository& repo, const Generators& generators,
                                                            const EvalOptions& options) {
  auto seeds = read_seeds(suite);
  if (!seeds) return std::unexpected(seeds.error());
  SplitEvaluation split{.split = suite.split, .cell = cell.name, .seed_procedures = seeds->procedures(), .runs = {}};
  EvalOptions run = options;
  for (std::size_t i = 0; i < std::max<std::size_t>(1, options.seeds); ++i) {
    run.seed = options.seed + i;
    auto e = evaluate(suite, cell, repo, *seeds, generators, run);
    if (!e) return std::unexpected(e.error());
    split.runs.push_back(std::move(*e));
    if (split.interrupted()) break;
  }
  return split;
}

std::string_view route_name(const ScenarioOutcome& outcome) {
  return outcome.route ? execute::to_string(*outcome.route) : not_handled;
}

}  // namespace mend::evaluate
