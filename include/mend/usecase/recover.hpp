#pragma once
// Handling contingencies (`mend recover`, docs/contingency.md): the procedures from a file, or the approved
// entries of the repository (the ones named, else the best approved match of each contingency that is valid
// now, never one a simulated reviewer approved); then the split, the derived disassembly and redo, the
// re-plan from now, and an independent check of the new schedule.
#include <mend/contingency/recover.hpp>
#include <mend/repository/repository.hpp>
#include <mend/usecase/failure.hpp>
#include <mend/usecase/recovery_input.hpp>

#include <expected>
#include <optional>
#include <string>
#include <vector>

namespace mend::usecase {

struct RecoverRequest {
  // The cell, the detection, the contingencies; its procedure file is read unless the procedures come from
  // the repository.
  RecoveryRequest inputs;
  bool from_repository = false;
  // From the repository: the approved entries to apply, one per contingency in order; empty = the best match.
  std::vector<repository::EntryId> entries;
};

struct RecoverResult {
  contingency::Recovery recovery;  // its notes begin with the entries the procedures came from
  model::Diagnostics checked;      // the independent check of the new schedule
  std::size_t contingencies = 0;
  std::string title;  // "CELL after CONTINGENCY", for charts
  // As `mend schedule` on the new cell and state: every remaining task planned and the check passed.
  [[nodiscard]] bool complete() const;
};

// `repo` is read only when the procedures come from it (it may be null otherwise). Failures: the inputs'
// (named), the repository's (an entry not approved, for another cell, approved by a simulated reviewer, or
// no approved match), a procedure the recovery rejects (input: the procedure file, or the repository).
[[nodiscard]] std::expected<RecoverResult, Failure> recover(const RecoverRequest& request,
                                                            const repository::Repository* repo);

}  // namespace mend::usecase
