// mend instruct "INSTRUCTION" CELL --contingency C (--state S | --at T): an expert's plain instruction read into
// a procedure (offline), validated, re-planned, and stored as proposed for review (docs/review.md).
#include "proposal.hpp"

#include <mend/generate/instruction.hpp>

#include <memory>

namespace mend::cli {
namespace {

const Registration registration{Command{
    "instruct",
    [](CLI::App& app, const GlobalOptions& global) -> std::function<int()> {
      app.description("Turn an expert's instruction into a proposed procedure for a contingency (offline reader)");
      app.footer(
          "Example: mend instruct \"r1 slowly moves away from the platform (10 s). Then a human checks for damage, 6 s.\"\n"
          "  CELL --contingency C --at T. What the reader does not understand is printed as \"could not read: ...\"\n"
          "and nothing is proposed. Exit codes: 0 a candidate, 1 none, 2 bad usage or unreadable input.");
      auto a = std::make_shared<ProposalArgs>();
      app.add_option("INSTRUCTION", a->instruction, "The expert's instruction, in plain words")->required();
      add_proposal_options(app, *a);
      return [a, &global] { return run_proposal(*a, global, "instruct", generate::instruct); };
    },
    73}};

}  // namespace
}  // namespace mend::cli
