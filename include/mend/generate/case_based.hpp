#pragma once
// The case-based generator (docs/generation.md): offline and deterministic, the embedded default. It adapts the
// examples nearest to the new contingency (ids renamed, agents mapped by role, kind and station, durations
// taken from the cell's task model where it has a like task), validates each candidate against the cell and
// ranks them; when no example is close enough it answers "no confident procedure" with the reason.
#include <mend/generate/generator.hpp>

#include <string>
#include <vector>

namespace mend::generate {

// How alike two contingencies are, in [0, 1], and why. A different category makes them unlike (score 0):
// a procedure for another kind of contingency is never a fitting answer.
struct Similarity {
  double score = 0;
  std::vector<std::string> agree;   // "same category (part)", "same failed-task verb (insert)", ...
  std::vector<std::string> differ;  // "category motion, not part", ...
};

// `cell` (and `state`) are where the new contingency's node and agent are looked up; `example_cell` where the
// example's are (null when unknown).
[[nodiscard]] Similarity similarity(const model::Contingency& wanted, const model::Cell& cell,
                                    const model::ExecutionState* state, const model::Contingency& example,
                                    const model::Cell* example_cell);

class CaseBasedGenerator final : public Generator {
 public:
  // Below this a candidate is not offered: its example is too unlike the contingency to be adapted with trust.
  static constexpr double min_confidence = 0.55;
  [[nodiscard]] Source source() const override { return Source::case_based; }
  [[nodiscard]] std::expected<Proposal, model::Error> generate(const Request& request) const override;
};

// The case-based proposal for a request, in one call (what `mend propose` runs without an LLM).
[[nodiscard]] std::expected<Proposal, model::Error> propose(const Request& request);

}  // namespace mend::generate
