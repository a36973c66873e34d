#include <mend/evaluate/judge.hpp>
#include <mend/evaluate/judge_check.hpp>
#include <mend/repository/files.hpp>

#include <algorithm>

namespace mend::evaluate {
namespace {

// The findings of one procedure applied in situ for its scenario.
std::expected<std::vector<std::string>, model::Error> judge_in_situ(const model::SuiteScenario& scenario,
                                                                   const model::Cell& cell,
                                                                   const procedure::Procedure& procedure,
                                                                   const EvalOptions& options) {
  std::vector<std::string> findings;
  execute::Procure procure = [&](const model::Cell& c, const model::ExecutionState& state, const model::Contingency&,
                                 const std::string&) -> std::expected<execute::Approval, model::Error> {
    findings = judge_procedure(scenario, c, state, procedure, options.validate);
    return execute::Approval{procedure, 0, "judge check"};
  };
  auto result = execute::run(cell, scenario_of(scenario), procure, run_options(options));
  if (!result) return std::unexpected(result.error());
  if (result->handled.empty())
    findings.push_back(result->stopped.empty() ? "the contingency was not handled" : "the run: " + result->stopped);
  else
    for (auto& f : judge_recovery(result->handled.front(), result->makespan)) findings.push_back(std::move(f));
  return findings;
}

}  // namespace

double JudgeCheck::recall() const {
  return negatives == 0 ? 1.0 : static_cast<double>(negatives_rejected) / static_cast<double>(negatives);
}

double JudgeCheck::precision() const {
  const std::size_t rejected = negatives_rejected + (positives - positives_accepted);
  return rejected == 0 ? 1.0 : static_cast<double>(negatives_rejected) / static_cast<double>(rejected);
}

std::vector<model::JudgeCase> seed_cases(const model::Suite& suite) {
  std::vector<model::JudgeCase> out;
  for (const auto& s : suite.scenarios)
    if (!s.seed.empty())
      out.push_back({.file = s.seed, .scenario = s.name, .at = s.at, .failed = s.contingency.failed, .correct = true,
                     .mark = s.mark});
  return out;
}

std::expected<JudgeCheck, model::Error> check_judge(const model::Suite& suite, const model::Cell& cell,
                                                    const std::vector<model::JudgeCase>& cases,
                                                    const EvalOptions& options) {
  JudgeCheck check;
  for (const auto& c : cases) {
    auto scenario = std::ranges::find(suite.scenarios, c.scenario, &model::SuiteScenario::name);
    if (scenario == suite.scenarios.end())
      return std::unexpected(model::Error{c.mark.str() + ": '" + c.scenario + "' is not a scenario of the suite"});
    model::SuiteScenario at = *scenario;
    at.at = c.at;
    if (!c.failed.empty()) at.contingency.failed = c.failed;
    auto file = repository::read_procedure_file(c.file.string());
    if (!file) return std::unexpected(file.error());
    for (const auto& p : *file) {
      auto findings = judge_in_situ(at, cell, p.procedure, options);
      if (!findings) {
        model::Error e = findings.error();
        e.message = c.file.string() + ": " + e.message;
        return std::unexpected(std::move(e));
      }
      JudgedCase judged{c, std::move(*findings)};
      (c.correct ? check.positives : check.negatives) += 1;
      if (c.correct && !judged.rejected()) ++check.positives_accepted;
      if (!c.correct && judged.rejected()) ++check.negatives_rejected;
      check.cases.push_back(std::move(judged));
    }
  }
  return check;
}

}  // namespace mend::evaluate
