// mend propose CELL --contingency C (--state S | --at T): the case-based generator's ranked candidates for a
// contingency, adapted from the nearest approved procedures of the repository, each with its structural diff
// and the re-planned makespan it would give; stored as proposed for review (docs/review.md).
#include "proposal.hpp"

#include <mend/generate/case_based.hpp>

#include <memory>

namespace mend::cli {
namespace {

const Registration registration{Command{
    "propose",
    [](CLI::App& app, const GlobalOptions& global) -> std::function<int()> {
      app.description("Propose procedures for a contingency from the repository's approved ones (case-based, offline)");
      app.footer(
          "Each candidate is validated, re-planned as `mend recover` would, and stored as proposed with its attempt;\n"
          "nothing is applied until it is approved (mend review approve). Exit codes: 0 at least one candidate,\n"
          "1 no confident procedure (the reason is printed), 2 bad usage or unreadable input.");
      auto a = std::make_shared<ProposalArgs>();
      add_proposal_options(app, *a);
      return [a, &global] { return run_proposal(*a, global, "propose", generate::propose); };
    },
    72}};

}  // namespace
}  // namespace mend::cli
