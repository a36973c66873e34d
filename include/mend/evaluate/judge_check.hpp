#pragma once
// The judge's own check (docs/eval.md): procedures known to be wrong (the suite's negative set) and known to
// be correct (the suite's scenario seeds and positive set), each applied in situ as `mend eval` applies an
// approved procedure (the cell run from the start, the contingency detected at the case's time with its
// failed task, the procedure applied with no delay, the run to its end) and then judged as `mend eval` judges.
// Recall is the share of negatives rejected; precision the share of rejected procedures that are negatives.
#include <mend/evaluate/evaluation.hpp>
#include <mend/model/suite.hpp>

#include <expected>
#include <string>
#include <vector>

namespace mend::evaluate {

struct JudgedCase {
  model::JudgeCase judge_case;
  std::vector<std::string> findings;  // why the judge rejects it; empty: accepted
  // Why it is not counted: it does not apply at the case's moment (refusing it is the validator's work, not the
  // judge's; a seed written for another moment of the line).
  std::string inapplicable;
  [[nodiscard]] bool rejected() const { return !findings.empty(); }
  [[nodiscard]] bool right() const { return !inapplicable.empty() || rejected() != judge_case.correct; }
};

struct JudgeCheck {
  std::vector<JudgedCase> cases;
  std::size_t negatives = 0, negatives_rejected = 0, positives = 0, positives_accepted = 0;
  std::size_t inapplicable = 0;  // not counted above
  [[nodiscard]] double recall() const;     // negatives rejected / negatives (1 when there are none)
  [[nodiscard]] double precision() const;  // negatives rejected / procedures rejected (1 when none is)
};

// The suite's scenario seeds as positives, each at its scenario's time and failed task.
[[nodiscard]] std::vector<model::JudgeCase> seed_cases(const model::Suite& suite);

// Judges every case of `cases` (normally the suite's judge cases and its seed cases). Errors are for input that
// cannot run at all (a procedure file that cannot be read, the first plan fails).
[[nodiscard]] std::expected<JudgeCheck, model::Error> check_judge(const model::Suite& suite, const model::Cell& cell,
                                                                  const std::vector<model::JudgeCase>& cases,
                                                                  const EvalOptions& options);

}  // namespace mend::evaluate
