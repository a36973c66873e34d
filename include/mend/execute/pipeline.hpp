#pragma once
// The recovery pipeline the executor calls on a contingency (docs/run.md): an approved procedure of the
// repository written for this very contingency (same name, or same failed node and category) that is valid
// now (no review needed), else a generator's valid candidates, best first, each checked for plausibility
// against the cell (contingency/plausibility.hpp), stored as proposed with its attempt (as `mend propose`
// stores them: execute/proposal_store.hpp) and shown to the reviewer until one is approved: the simulated reviewer (a stated model: a lognormal delay capped like the
// paper's human model; it rejects an implausible candidate) or a person at the terminal, who sees the
// findings and decides. Every verdict is recorded, a simulated reviewer's marked so: it serves simulations only.
#include <mend/execute/executor.hpp>
#include <mend/generate/generator.hpp>
#include <mend/repository/repository.hpp>

#include <atomic>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>

namespace mend::execute {

// How long the simulated reviewer takes to read and approve a proposal: lognormal with this median and
// log-standard-deviation, never more than the cap (the paper caps its human model at 10 minutes).
struct ReviewDelay {
  double median_s = 30;
  double sigma = 0.5;
  double cap_s = 600;
};

// A reviewer's answer on one candidate, and how long it took (the cell waits that long). A reviewer who
// changed the candidate approves the changed version: it is stored as an edit of the candidate, and it is
// what the cell applies.
struct Verdict {
  bool approve = false;
  std::string reviewer;
  std::string reason;
  double delay_s = 0;
  std::optional<procedure::Procedure> edited;  // only with approve
  // Given by a model of a reviewer (or a policy), not a person: the repository serves its approval to
  // simulations only (repository::Use).
  bool simulated = false;
};
using Reviewer = std::function<Verdict(const generate::Candidate& candidate, const model::Contingency& contingency)>;

// Approves every plausible candidate after a lognormal delay, drawn from a generator seeded by `seed` and what
// is reviewed (the contingency, the candidate), so the same review always takes the same time; rejects an
// implausible one (Candidate::implausible) with the findings as the reason. Its verdicts are simulated.
[[nodiscard]] Reviewer simulated_reviewer(ReviewDelay delay = {}, std::string name = "simulated reviewer",
                                          std::uint64_t seed = 1);
// Shows the candidate with its plausibility findings on `out` and reads one line from `in`: "y" approves,
// anything else rejects (a word other than "n" is the reason). The wait is the real time the person took.
[[nodiscard]] Reviewer terminal_reviewer(std::istream& in, std::ostream& out, std::string name);

struct PipelineOptions {
  std::size_t k = 3;           // examples retrieved for a generator
  std::size_t candidates = 3;  // candidates a generator offers the reviewer at most
  Reviewer reviewer = simulated_reviewer();
  procedure::ValidateOptions validate;
  schedule::PlanOptions plan;  // how a candidate is re-planned for its plausibility check
  // Whether the run is a simulation: only a simulation retrieves (as answers and as examples) the
  // approvals of simulated reviewers. A run a person reviews is real.
  repository::Use use = repository::Use::real;
  // Called, when set, in the transaction that stores an approval (or for an approved entry taken as it is),
  // so that what it writes commits with the approval (the run log's record): an error undoes both.
  std::function<std::expected<void, model::Error>(const Approval&)> on_approval;
  // Ctrl-C: a verdict given once it is set (a review it cut off) is not stored, nor are the attempts
  // of the contingency; the resumed run asks again.
  const std::atomic<bool>* cancel = nullptr;
};

class RepositoryPipeline {
 public:
  // `generator` answers contingencies, `instruction_reader` those with an expert's instruction; the
  // repository and both generators must outlive the pipeline.
  RepositoryPipeline(repository::Repository& repo, const generate::Generator& generator,
                     const generate::Generator& instruction_reader, PipelineOptions options);
  std::expected<Approval, model::Error> operator()(const model::Cell& cell, const model::ExecutionState& state,
                                                   const model::Contingency& contingency,
                                                   const std::string& instruction);
  // As the executor takes it.
  [[nodiscard]] Procure procure();
  // The request the pipeline hands a generator: the k approved entries most like the contingency as examples,
  // as options.use may see them (the cell must outlive the request).
  [[nodiscard]] std::expected<generate::Request, model::Error> request(const model::Cell& cell,
                                                                       const model::ExecutionState& state,
                                                                       const model::Contingency& contingency,
                                                                       const std::string& instruction) const;

 private:
  repository::Repository& repo_;
  const generate::Generator& generator_;
  const generate::Generator& instruction_reader_;
  PipelineOptions options_;
};

}  // namespace mend::execute
