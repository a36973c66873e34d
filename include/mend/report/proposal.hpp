#pragma once
// The JSON of a proposal: a generated candidate with what approving it would do (its re-plan from the moment
// of detection), one shape for `mend propose --json`, the run's reviews and the console's inbox.
#include <mend/contingency/recover.hpp>
#include <mend/generate/generator.hpp>
#include <mend/report/json.hpp>
#include <mend/repository/repository.hpp>

#include <optional>

namespace mend::report {

struct ProposalView {
  const generate::Candidate& candidate;  // its `implausible` holds the plausibility findings, when checked
  const contingency::Recovery* recovery = nullptr;  // the re-plan with it, when it could be made
  const model::Error* not_replanned = nullptr;      // otherwise: why not
  std::optional<repository::EntryId> entry;         // the repository entry it is stored as, when stored
};

// {name, code, score, valid, example, notes, implausible, diagnostics, entry: id | null,
//  recovery: the recovery shape | null, recovery_error?: {kind, message, where?, fix?}}.
[[nodiscard]] Json proposal(const ProposalView& proposal);

}  // namespace mend::report
