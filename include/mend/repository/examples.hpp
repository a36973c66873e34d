#pragma once
// The repository's entries as the generators take them (generate::Example), and generated examples back as
// proposals: the generators never see the repository.
#include <mend/generate/example.hpp>
#include <mend/model/state.hpp>
#include <mend/procedure/validate.hpp>
#include <mend/repository/repository.hpp>

#include <expected>
#include <optional>
#include <vector>

namespace mend::repository {

// The example of an entry: id "entry N", its cell, contingency, canonical code and source word.
[[nodiscard]] generate::Example to_example(const Entry& entry);
[[nodiscard]] std::vector<generate::Example> to_examples(const std::vector<Match>& matches);

// The proposal that stores an example: its code parsed back (errors name the example's id), its cell, and its
// source word read (errors list the words).
[[nodiscard]] std::expected<Proposal, model::Error> to_proposal(const generate::Example& example,
                                                                const Signals& signals);

// The approved entry to apply for a contingency without asking anyone (`mend recover --from-repo`, the
// executor's first step): the best match written for the same cell and, when the contingency has a category,
// the same category, that shares words with it and validates in `state`; nullopt when there is none. Real use
// never gets an approval of a simulated reviewer.
[[nodiscard]] std::expected<std::optional<Entry>, model::Error> best_approved(
    const Repository& repo, const model::Contingency& contingency, const model::Cell& cell,
    const model::ExecutionState& state, const procedure::ValidateOptions& options, Use use);

}  // namespace mend::repository
