#include <mend/evaluate/judge.hpp>
#include <mend/evaluate/judge_check.hpp>
#include <mend/procedure/apply.hpp>
#include <mend/repository/files.hpp>

#include <algorithm>

namespace mend::evaluate {
namespace {

// The verdict on one procedure applied in situ for its scenario.
std::expected<JudgedCase, model::Error> judge_in_situ(const model::JudgeCase& c, const model::SuiteScenario& scenario,
                                                      const model::Cell& cell, const procedure::Procedure& procedure,
                                                      const EvalOptions& options) {
  JudgedCase out{c, {}, {}};
  execute::Procure procure = [&](const model::Cell& at_cell, const model::ExecutionState& state,
                                 const model::Contingency&,
                                 const std::string&) -> std::expected<execute::Approval, model::Error> {
    if (auto applied = procedure::apply(procedure, at_cell, state, options.validate); !applied) {
      const auto& e = applied.error();
      out.inapplicable = e.details.items.empty() ? e.message : e.details.items.front().message;
      return std::unexpected(applied.error());
    }
    out.findings = judge_procedure(scenario, at_cell, state, procedure, options.validate);
    return execute::Approval{procedure, 0, "judge check"};
  };
  auto result = execute::run(cell, scenario_of(scenario), procure, run_options(options));
  if (!result) return std::unexpected(result.error());
  if (!out.inapplicable.empty()) return out;
  if (result->handled.empty())
    out.findings.push_back(result->stopped.empty() ? "the contingency was not handled" : "the run: " + result->stopped);
  else if (result->complete)
    for (auto& f : judge_recovery(result->handled.front(), result->makespan)) out.findings.push_back(std::move(f));
  return out;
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
      auto judged = judge_in_situ(c, at, cell, p.procedure, options);
      if (!judged) {
        model::Error e = judged.error();
        e.message = c.file.string() + ": " + e.message;
        return std::unexpected(std::move(e));
      }
      if (!judged->inapplicable.empty()) {
        ++check.inapplicable;
      } else if (c.correct) {
        ++check.positives;
        if (!judged->rejected()) ++check.positives_accepted;
      } else {
        ++check.negatives;
        if (judged->rejected()) ++check.negatives_rejected;
      }
      check.cases.push_back(std::move(*judged));
    }
  }
  return check;
}

}  // namespace mend::evaluate
