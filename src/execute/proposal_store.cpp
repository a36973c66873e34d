#include <mend/execute/proposal_store.hpp>

#include <mend/repository/examples.hpp>

#include <utility>

namespace mend::execute {

repository::Source source_of(const generate::Proposal& proposal) {
  return repository::source_of(proposal.source);
}

ProposalStore::ProposalStore(repository::Repository& repo, const model::Cell& cell,
                             const model::Contingency& contingency, const generate::Proposal& proposal,
                             std::string instruction)
    : repo_(repo),
      cell_(cell),
      contingency_(contingency),
      proposal_(proposal),
      instruction_(std::move(instruction)),
      signals_(repository::signals(contingency, cell)),
      carrier_(proposal.attempts.size()),
      stored_(proposal.attempts.size(), false) {
  for (std::size_t i = 0; i < proposal.candidates.size(); ++i) {
    const auto& c = proposal.candidates[i];
    if (c.valid() && c.attempt && *c.attempt < carrier_.size() && !carrier_[*c.attempt]) carrier_[*c.attempt] = i;
  }
}

std::vector<model::Attempt> ProposalStore::carried_by(std::size_t index) const {
  const auto& c = proposal_.candidates[index];
  if (!c.attempt || *c.attempt >= carrier_.size()) return {generate::candidate_attempt(proposal_, c, instruction_)};
  if (carrier_[*c.attempt] != index) return {};
  return {proposal_.attempts[*c.attempt]};
}

std::expected<void, model::Error> ProposalStore::store_attempts() {
  if (std::exchange(attempts_stored_, true)) return {};
  std::vector<model::Attempt> alone;
  for (std::size_t i = 0; i < proposal_.attempts.size(); ++i)
    if (!carrier_[i]) {
      alone.push_back(proposal_.attempts[i]);
      stored_[i] = true;
    }
  for (const auto& c : proposal_.candidates)
    if (!c.valid() && (!c.attempt || *c.attempt >= proposal_.attempts.size()))
      alone.push_back(generate::candidate_attempt(proposal_, c, instruction_));
  if (!proposal_.confident())
    alone.push_back({.generator = proposal_.generator,
                     .prompt = instruction_,
                     .outcome = model::AttemptOutcome::no_candidate,
                     .detail = proposal_.no_confident_reason});
  if (alone.empty()) return {};
  return repo_.record_attempts(cell_.name, contingency_, alone);
}

std::expected<repository::EntryId, model::Error> ProposalStore::propose(std::size_t index) {
  const auto& c = proposal_.candidates[index];
  auto id = repo_.propose({c.procedure, cell_.name, source_of(proposal_), signals_, {}}, carried_by(index));
  if (id && c.attempt && *c.attempt < stored_.size() && carrier_[*c.attempt] == index) stored_[*c.attempt] = true;
  return id;
}

std::expected<void, model::Error> ProposalStore::store_unproposed() {
  std::vector<model::Attempt> left;
  for (std::size_t i = 0; i < stored_.size(); ++i)
    if (!stored_[i]) {
      left.push_back(proposal_.attempts[i]);
      stored_[i] = true;
    }
  if (left.empty()) return {};
  return repo_.record_attempts(cell_.name, contingency_, left);
}

std::expected<std::vector<std::optional<repository::EntryId>>, model::Error> store_proposal(
    repository::Repository& repo, const model::Cell& cell, const model::Contingency& contingency,
    const generate::Proposal& proposal, const std::string& instruction) {
  ProposalStore store(repo, cell, contingency, proposal, instruction);
  if (auto stored = store.store_attempts(); !stored) return std::unexpected(stored.error());
  std::vector<std::optional<repository::EntryId>> entries(proposal.candidates.size());
  for (std::size_t i = 0; i < proposal.candidates.size(); ++i) {
    if (!proposal.candidates[i].valid()) continue;
    auto id = store.propose(i);
    if (!id) return std::unexpected(id.error());
    entries[i] = *id;
  }
  return entries;
}

}  // namespace mend::execute
