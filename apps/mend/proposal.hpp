#pragma once
// What `mend propose` and `mend instruct` share: the contingency and the state at detection read like
// `mend recover` reads them, the nearest approved procedures retrieved from the repository as examples, a
// generator run on them, each candidate re-planned to show the makespan it would give, and every candidate
// stored as proposed with its attempt. Nothing is applied; an explicit auto-approve policy (for simulation,
// off by default) approves the best candidate.
#include "command.hpp"
#include "detection_arguments.hpp"
#include "llm_choice.hpp"

#include <mend/usecase/cell_input.hpp>
#include <mend/generate/generator.hpp>
#include <mend/generate/prompt.hpp>

#include <CLI/CLI.hpp>

#include <cstdint>
#include <expected>
#include <optional>
#include <string>
#include <vector>

namespace mend::cli {

struct ProposalArgs {
  usecase::CellInput input;
  DetectionArgs detection;
  std::string repo;
  std::size_t k = 3;
  std::size_t candidates = 3;
  usecase::CellInput example_cells;  // the cells examples were written for
  bool auto_approve = false;
  std::string reviewer;
  std::string instruction;
  bool json = false;
  usecase::LlmSettings llm;  // the LLM, when one is configured and --offline is not given
  generate::LlmFormat format = generate::LlmFormat::code;
  bool show_prompt = false;
};

void add_proposal_options(CLI::App& app, ProposalArgs& args);

// Runs the whole proposal; `command` names it in messages ("propose", "instruct"). The LLM generator of
// args.format answers when an LLM is configured, with `offline` as its fallback; otherwise `offline` answers
// and one line on standard error says so.
int run_proposal(const ProposalArgs& args, const GlobalOptions& global, const std::string& command,
                 const generate::Generator& offline);

}  // namespace mend::cli
