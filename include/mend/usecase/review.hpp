#pragma once
// What an expert decides on, the same in every front end (the console's inbox, `mend review edit`): what
// approving a procedure would do at the moment of its contingency, and the one check of an expert's changed
// version. Wherever the state at detection is known (a live run's review), an edit is checked against it and
// must apply then; where it is not (an entry of the repository), against the cell alone.
#include <mend/contingency/recover.hpp>
#include <mend/model/cell.hpp>
#include <mend/model/contingency.hpp>
#include <mend/model/diagnostic.hpp>
#include <mend/model/state.hpp>
#include <mend/procedure/procedure.hpp>
#include <mend/report/proposal.hpp>

#include <expected>
#include <optional>
#include <string>
#include <vector>

namespace mend::usecase {

// The moment a procedure is for: the cell (null: not known), the state at detection (null: not known) and
// the makespan of the plan in force then.
struct Moment {
  const model::Cell* cell = nullptr;
  const model::ExecutionState* state = nullptr;
  double makespan_before = 0;
};

// What approving a procedure would do at the moment: the recovery it leads to (its diff and re-plan), or why
// it would not apply.
struct Preview {
  std::optional<contingency::Recovery> recovery;
  std::optional<model::Error> problem;  // set when there is no recovery
};
// A candidate with its preview, in report's one proposal shape.
[[nodiscard]] report::ProposalView proposal_view(const generate::Candidate& candidate, const Preview& preview,
                                                 std::optional<repository::EntryId> entry = std::nullopt);

// Runs the planner: needs the cell and the state.
[[nodiscard]] Preview preview(const Moment& at, const model::Contingency& contingency,
                              const procedure::Procedure& procedure, const contingency::RecoverOptions& options);

struct CheckedEdit {
  procedure::Procedure procedure;  // the edit, answering the reviewed contingency unless it names its own
  model::Diagnostics warnings;
  std::optional<Preview> preview;  // when the state at detection is known
};

// An expert's changed version of the procedure that answers `reviewed`, as read (`edit`: its origin for
// messages): exactly one procedure; one whose code names no contingency answers the reviewed one; it must
// validate against the cell, with the state at detection when known, and then apply at that moment. A
// refusal (kind invalid) names the rule broken and carries the findings as details; nothing is stored.
[[nodiscard]] std::expected<CheckedEdit, model::Error> check_edit(std::vector<procedure::Procedure> parsed,
                                                                  const std::string& edit,
                                                                  const model::Contingency& reviewed,
                                                                  const Moment& at,
                                                                  const contingency::RecoverOptions& options);

}  // namespace mend::usecase
