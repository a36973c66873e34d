#pragma once
// The JSON of the repository's results (docs/repository.md, docs/review.md), for every front end.
#include <mend/report/json.hpp>
#include <mend/repository/repository.hpp>

#include <vector>

namespace mend::report {

// {name?, category?, failed?, agent?, part?, description?}: the fields that are set.
[[nodiscard]] Json contingency(const model::Contingency& contingency);

// {id, cell, name, status, source, contingency, signals: {agent_kind, station}, created, review?: {reviewer,
// reason, time}, edits?, superseded_by?, operations, code}.
[[nodiscard]] Json entry(const repository::Entry& entry);

// {generator, model, repair_round, outcome, detail, validation, tokens: {prompt, completion, total} (null when
// the server did not say), latency_s, prompt_characters, prompt?, raw_answer?}: the texts only when asked for.
[[nodiscard]] Json attempt(const model::Attempt& attempt, bool texts);
// The same for a stored attempt, with its {id, time}.
[[nodiscard]] Json attempt(const repository::StoredAttempt& attempt, bool texts);

// {rank, score, text, shared_words, same_category, same_agent_kind, same_station, same_cell, entry}.
[[nodiscard]] Json match(std::size_t rank, const repository::Match& match);

}  // namespace mend::report
