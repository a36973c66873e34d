#pragma once
// The offline instruction reader (docs/generation.md): turns an expert's plain, structured instruction into a
// procedure without a language model, deterministically. It reads one step per clause — who (an agent's id or
// a role: "the human", "the robot at station C", "another robot"), what (a verb and its object, which name
// the task), how long ("(10 s)", "6 s", "2 min") — and how steps relate: in order ("then", "after that",
// "finally", "after ...", "before ...") or at once ("while", "at the same time", "meanwhile"). A missing duration
// is estimated from a like task (the failed task for a re-attempt, the task model, the examples) and the
// estimate is noted; whatever it cannot read is named in "could not read: ..." and nothing is proposed.
#include <mend/generate/generator.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mend::generate {

struct Reading {
  std::optional<procedure::Procedure> procedure;  // empty when anything could not be read
  std::vector<std::string> notes;                 // roles resolved, durations estimated
  std::vector<std::string> not_read;              // each: what was not understood, where, and how to say it
};

// Reads `request.instruction` against the request's cell, state, contingency and examples (for estimates).
[[nodiscard]] Reading read_instruction(const Request& request);

class InstructionReader final : public Generator {
 public:
  [[nodiscard]] Source source() const override { return Source::instruction; }
  // One candidate (score 1, less for each estimated duration), or no confident procedure with "could not
  // read: ..." or the validation errors as the reason.
  [[nodiscard]] std::expected<Proposal, model::Error> generate(const Request& request) const override;
};

// The offline reading of the request's instruction, in one call (what `mend instruct` runs without an LLM).
[[nodiscard]] std::expected<Proposal, model::Error> instruct(const Request& request);

}  // namespace mend::generate
