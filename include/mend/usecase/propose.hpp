#pragma once
// Proposing procedures for one contingency (`mend propose`, `mend instruct`, docs/review.md): the cell, the
// state at detection and the contingency read as a recovery reads them, the nearest approved procedures
// retrieved from the repository as examples, a generator run on them, each candidate re-planned to show the
// makespan it would give and checked for plausibility, and every candidate stored as proposed with its
// attempt (execute::store_proposal, as a run's pipeline stores them). Nothing is applied; an explicit
// auto-approve policy (for simulation, off by default) approves the best candidate, as a simulated approval.
#include <mend/contingency/recover.hpp>
#include <mend/generate/generator.hpp>
#include <mend/generate/prompt.hpp>
#include <mend/repository/repository.hpp>
#include <mend/usecase/review.hpp>
#include <mend/usecase/failure.hpp>
#include <mend/usecase/recovery_input.hpp>

#include <expected>
#include <optional>
#include <string>
#include <vector>

namespace mend::usecase {

struct ProposalRequest {
  RecoveryRequest detection;  // the cell, the state at detection, the contingency file (one contingency), the rules
  // The cells examples written for another cell were written for (their agents are mapped by kind and station).
  std::vector<CellFiles> example_cells;
  std::size_t k = 3;           // approved procedures retrieved as examples
  std::size_t candidates = 3;  // offered at most
  std::string instruction;     // an expert's, for the generators that read one; stored with the attempts
  bool auto_approve = false;   // the simulation policy: approve the best plausible candidate re-planned completely
  std::string reviewer = "auto-approve policy";  // who the policy's approval names
};

// The request's inputs, read and checked; what propose() and proposal_prompt() work on.
struct ProposalInputs {
  ProposalRequest request;
  DetectionInputs detection;
  model::Contingency contingency;  // the one contingency
  std::vector<io::LoadedCell> example_cells;
};

// Usage failures: an instruction that is not clean UTF-8 text, a contingency file holding more than one.
// Input failures name the file (the cell, rules, state, contingency, an example cell).
[[nodiscard]] std::expected<ProposalInputs, Failure> read_proposal_inputs(const ProposalRequest& request);

// A candidate as offered: the recovery its re-plan gives (or why there is none) and where it was stored.
// What is implausible about a valid candidate is in the candidate's own `implausible`.
struct Offer {
  Preview preview;
  std::optional<repository::EntryId> entry;
};

struct ProposalResult {
  model::Contingency contingency;
  std::vector<repository::Match> examples;  // retrieved, best first
  double nominal_makespan = 0;              // what every re-plan is measured against
  generate::Proposal proposal;
  std::vector<Offer> offers;  // one per proposal.candidates, in their order
  std::optional<repository::EntryId> auto_approved;
  [[nodiscard]] bool confident() const { return proposal.confident(); }
};

// The generator's request for these inputs: the examples retrieved from `repo` (the cells must outlive it).
[[nodiscard]] std::expected<generate::Request, Failure> generator_request(const ProposalInputs& inputs,
                                                                          const repository::Repository& repo,
                                                                          std::vector<repository::Match>* matches = nullptr);

// The whole proposal, stored in one transaction of `repo` (which must exist). Failures: the generator's
// (input: the contingency file), the nominal plan's (input: the cell), the repository's.
[[nodiscard]] std::expected<ProposalResult, Failure> propose(const ProposalInputs& inputs, repository::Repository& repo,
                                                            const generate::Generator& generator);

}  // namespace mend::usecase
