#pragma once
// What every procedure generator takes and gives (docs/generation.md): the cell and the contingency in, a
// ranked list of validated candidates out, or "no confident procedure" with the reason. Generators differ in
// how they produce candidates (adapting examples, reading an expert's instruction, asking a model); all of
// them validate with the procedure module's validator against the cell, so a candidate's diagnostics are
// those `mend procedure check` would print.
#include <mend/generate/example.hpp>
#include <mend/model/attempt.hpp>
#include <mend/model/cell.hpp>
#include <mend/model/contingency.hpp>
#include <mend/model/diagnostic.hpp>
#include <mend/model/state.hpp>
#include <mend/procedure/procedure.hpp>
#include <mend/procedure/validate.hpp>

#include <expected>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mend::generate {

struct Request {
  const model::Cell* cell = nullptr;              // required: the cell the procedure is for
  // The state at detection, if known (done history is checked); the front ends give it with the failed node's
  // running tasks stopped as failed attempts (model/detection.hpp), so that an agent model may name them.
  const model::ExecutionState* state = nullptr;
  model::Contingency contingency;                 // `failed`, when set, names a node of the cell
  std::vector<Example> examples;                  // the k nearest examples, best first (as retrieval ranks them)
  std::string instruction;                        // an expert's instruction, for generators that read one
  procedure::ValidateOptions validate;            // how candidates are validated (planning node, rules)
  // The cell an example was written for, by its name; null when unknown. The request's own cell is always
  // known. Lets a generator see the kinds and stations of an example's agents.
  std::function<const model::Cell*(std::string_view cell_name)> example_cell;
  std::size_t max_candidates = 3;
};

struct Candidate {
  procedure::Procedure procedure;
  std::string code;                  // its canonical code text (procedure::print_code), contingency header included
  model::Diagnostics diagnostics;    // validation against the cell (warnings only for a ranked candidate)
  double score = 0;                  // confidence in [0, 1]; candidates are ranked by it, highest first
  std::vector<std::string> notes;    // how it was made: the example adapted, renames, durations estimated
  std::string example_id;            // the example it was adapted from; empty when none
  std::optional<std::size_t> attempt;  // the Proposal::attempts entry that produced it, when the generator kept one
  // What is implausible about it against the cell's own ranges (contingency/plausibility.hpp): set by the
  // review pipeline before a reviewer sees it; empty = plausible, or not checked (generators leave it empty).
  std::vector<std::string> implausible;
  [[nodiscard]] bool valid() const { return !diagnostics.has_errors(); }
};

// Where a generated procedure came from: the generator that made it. The repository keeps it with every entry
// (repository::Source adds the sources that are no generator: seed files and people).
enum class Source { case_based, llm_code, llm_tree, llm_language, instruction };
[[nodiscard]] std::string_view to_string(Source source);  // "case-based", "llm-code", ..., "instruction"

struct Proposal {
  Source source = Source::case_based;  // the generator that answered (a fallback's, when it answered instead)
  std::string generator;               // its name, to_string(source), as messages and attempts show it
  std::vector<Candidate> candidates;  // best first; empty = no confident procedure
  std::string no_confident_reason;    // why there is no candidate, when there is none
  std::vector<std::string> notes;     // about the attempt as a whole, e.g. examples skipped and why
  // Every try the generator made (LLM requests and repair rounds), in order, for the repository to keep.
  // Offline generators leave it empty: their candidates are their attempts.
  std::vector<model::Attempt> attempts;
  // When a model was asked: the request whose answer first held a valid procedure, 0 for the first answer, n for
  // the n-th repair round. Empty when no answer did (a fallback's candidates do not count) or no model was asked.
  std::optional<int> valid_at_round;
  [[nodiscard]] bool confident() const { return !candidates.empty(); }
  [[nodiscard]] bool first_answer_valid() const { return valid_at_round == 0; }
};

class Generator {
 public:
  virtual ~Generator() = default;
  [[nodiscard]] virtual Source source() const = 0;
  [[nodiscard]] std::string_view name() const { return to_string(source()); }
  // Errors (kind invalid) are reserved for a request that cannot be answered at all: no cell, or a contingency
  // naming a node or agent the cell does not have. Everything else is a Proposal, possibly not confident.
  [[nodiscard]] virtual std::expected<Proposal, model::Error> generate(const Request& request) const = 0;
};

// Checks what every generator needs of a request (see Generator::generate).
[[nodiscard]] std::expected<void, model::Error> check_request(const Request& request);

// The candidate for a procedure: canonical code, validation against the request's cell and state.
[[nodiscard]] Candidate make_candidate(procedure::Procedure procedure, const Request& request, double score,
                                       std::vector<std::string> notes, std::string example_id = {});

// The attempt a candidate stands for: the one the generator kept (Candidate::attempt), else one made from
// the candidate itself (offline generators), with `prompt` as its prompt (an instruction, or empty).
[[nodiscard]] model::Attempt candidate_attempt(const Proposal& proposal, const Candidate& candidate,
                                               const std::string& prompt);

// Orders candidates best first (valid before invalid, then score, then name, so the order is deterministic),
// drops later ones with the same operations as an earlier one, keeps at most `max`.
void rank(std::vector<Candidate>& candidates, std::size_t max);

}  // namespace mend::generate
