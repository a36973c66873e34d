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
      app.description("Turn an expert's instruction into a proposed procedure for a contingency (LLM or offline reader)");
      app.footer(
          "Example: mend instruct \"r1 slowly moves away from the platform (10 s). Then a human checks for damage, 6 s.\"\n"
          "  CELL --contingency C --at T. With an LLM configured (OPENAI_BASE_URL / OPENAI_API_KEY and\n"
          "MEND_LLM_MODEL, or --llm-url/--llm-model) the model translates the instruction (language-to-code) and the\n"
          "offline reader is the fallback; without one the offline reader answers, and what it does not understand\n"
          "is printed as \"could not read: ...\" and nothing is proposed. Exit codes: 0 a candidate, 1 none, 2 bad\n"
          "usage or unreadable input.");
      auto a = std::make_shared<ProposalArgs>();
      a->format = generate::LlmFormat::language;
      app.add_option("INSTRUCTION", a->instruction, "The expert's instruction, in plain words")->required();
      add_proposal_options(app, *a);
      return [a, &global] {
        static const generate::InstructionReader offline;
        return run_proposal(*a, global, "instruct", offline);
      };
    },
    73}};

}  // namespace
}  // namespace mend::cli
