// mend propose CELL --contingency C (--state S | --at T): the case-based generator's ranked candidates for a
// contingency, adapted from the nearest approved procedures of the repository, each with its structural diff
// and the re-planned makespan it would give; stored as proposed for review (docs/review.md).
#include "proposal.hpp"

#include <mend/generate/case_based.hpp>

#include <map>
#include <memory>

namespace mend::cli {
namespace {

const Registration registration{Command{
    "propose",
    [](CLI::App& app, const GlobalOptions& global) -> std::function<int()> {
      app.description("Propose procedures for a contingency from the repository's approved ones (LLM or case-based)");
      app.footer(
          "With an LLM configured (OPENAI_BASE_URL / OPENAI_API_KEY and MEND_LLM_MODEL, or --llm-url/--llm-model)\n"
          "the model adapts the retrieved examples (--format code, or tree for the paper's dictionary baseline);\n"
          "invalid answers get up to --repair-rounds more requests, then the case-based generator answers. Without\n"
          "one the case-based generator answers offline and one line says so. Each candidate is validated,\n"
          "re-planned as `mend recover` would, and stored as proposed with its attempts; nothing is applied until\n"
          "it is approved (mend review approve). Exit codes: 0 at least one candidate, 1 no confident procedure\n"
          "(the reason is printed), 2 bad usage or unreadable input.");
      auto a = std::make_shared<ProposalArgs>();
      add_proposal_options(app, *a);
      app.add_option("--format", a->format, "What the LLM writes: code (code-to-code) or tree (the dictionary baseline)")
          ->transform(CLI::CheckedTransformer(
              std::map<std::string, generate::LlmFormat>{{"code", generate::LlmFormat::code},
                                                         {"tree", generate::LlmFormat::tree}}))
          ->default_str("code");
      return [a, &global] {
        static const generate::CaseBasedGenerator offline;
        return run_proposal(*a, global, "propose", offline);
      };
    },
    72}};

}  // namespace
}  // namespace mend::cli
