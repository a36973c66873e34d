#pragma once
// The repository's entries as the generators take them (generate::Example), and generated examples back as
// proposals: the generators never see the repository.
#include <mend/generate/example.hpp>
#include <mend/repository/repository.hpp>

#include <expected>
#include <vector>

namespace mend::repository {

// The example of an entry: id "entry N", its cell, contingency, canonical code and source word.
[[nodiscard]] generate::Example to_example(const Entry& entry);
[[nodiscard]] std::vector<generate::Example> to_examples(const std::vector<Match>& matches);

// The proposal that stores an example: its code parsed back (errors name the example's id), its cell, and its
// source word read (errors list the words).
[[nodiscard]] std::expected<Proposal, model::Error> to_proposal(const generate::Example& example,
                                                                const Signals& signals);

}  // namespace mend::repository
