#pragma once
// How a generator's answer is kept in the repository, the same for `mend propose`/`mend instruct` and for a
// run's recovery pipeline: every attempt is kept once, in the order made. Each valid candidate is stored as
// proposed with the attempt that produced it (the first candidate of an answer carries it, the others none);
// the attempts no stored candidate carries (requests that gave nothing valid, an offline generator's invalid
// candidates, and for an answer without any candidate the reason) are stored on their own. The caller holds
// the transaction: a proposal stored in several steps (one candidate per review) uses the class, one stored
// at once store_proposal.
#include <mend/generate/generator.hpp>
#include <mend/repository/repository.hpp>

#include <expected>
#include <optional>
#include <string>
#include <vector>

namespace mend::execute {

// Where the candidates of a proposal came from, as the repository records it.
[[nodiscard]] repository::Source source_of(const generate::Proposal& proposal);

class ProposalStore {
 public:
  // Everything given must outlive the store; `instruction` is the prompt of the attempts an offline generator
  // leaves to its candidates.
  ProposalStore(repository::Repository& repo, const model::Cell& cell, const model::Contingency& contingency,
                const generate::Proposal& proposal, std::string instruction);
  // The attempts no valid candidate carries; only the first call stores anything.
  std::expected<void, model::Error> store_attempts();
  // Stores the valid candidate proposal.candidates[index] as proposed, with its attempt if it carries one.
  std::expected<repository::EntryId, model::Error> propose(std::size_t index);
  // The attempts of valid candidates never proposed (a reviewer approved an earlier one), on their own.
  std::expected<void, model::Error> store_unproposed();

 private:
  [[nodiscard]] std::vector<model::Attempt> carried_by(std::size_t index) const;

  repository::Repository& repo_;
  const model::Cell& cell_;
  const model::Contingency& contingency_;
  const generate::Proposal& proposal_;
  std::string instruction_;
  repository::Signals signals_;
  std::vector<std::optional<std::size_t>> carrier_;  // per attempt: the valid candidate that carries it
  std::vector<bool> stored_;                          // per attempt
  bool attempts_stored_ = false;
};

// The whole proposal at once (store_attempts, then every valid candidate): each candidate's entry, none for
// an invalid one, in the candidates' order.
[[nodiscard]] std::expected<std::vector<std::optional<repository::EntryId>>, model::Error> store_proposal(
    repository::Repository& repo, const model::Cell& cell, const model::Contingency& contingency,
    const generate::Proposal& proposal, const std::string& instruction);

}  // namespace mend::execute
