#include "proposal.hpp"

#include "activity.hpp"
#include "cell_arguments.hpp"
#include "output.hpp"
#include "repository_arguments.hpp"

#include <mend/model/number.hpp>
#include <mend/report/proposal.hpp>
#include <mend/report/repository.hpp>
#include <mend/report/text.hpp>
#include <mend/usecase/propose.hpp>

#include <algorithm>
#include <iostream>

namespace mend::cli {
namespace {

using repository::Repository;
using usecase::Offer;

void print_offer(std::size_t rank, const generate::Candidate& c, const Offer& o) {
  std::cout << rank << ". " << (o.entry ? "entry " + std::to_string(*o.entry) + " (proposed)" : std::string("not stored"))
            << "  " << c.procedure.name << "  score " << model::format_number(c.score, 2)
            << (c.example_id.empty() ? std::string() : "  adapted from " + c.example_id) << "\n";
  for (const auto& n : c.notes) std::cout << "   note: " << n << "\n";
  std::cout << c.diagnostics.str();
  for (const auto& f : c.implausible) std::cout << "   WARNING: " << f << "\n";
  if (!o.preview.recovery) {
    std::cout << "   not re-planned: " << o.preview.problem->message << "\n";
    return;
  }
  const auto& r = *o.preview.recovery;
  for (const auto& line : report::diff_lines(r.diffs.front())) std::cout << "   " << line << "\n";
  std::cout << "   re-planned makespan " << model::format_number(r.plan.schedule.makespan) << " s (nominal "
            << model::format_number(r.nominal_makespan) << " s, delta " << (r.delta() >= 0 ? "+" : "")
            << model::format_number(r.delta()) << " s), " << schedule::to_string(r.plan.schedule.status) << "; "
            << r.undo.size() << " undo, " << r.redo.size() << " redo tasks derived\n";
}

// One line per LLM request: what it gave, in how long, for how many tokens.
void print_attempts(const std::vector<model::Attempt>& attempts) {
  for (const auto& t : attempts) {
    std::cout << "  " << t.generator << " request " << t.repair_round + 1
              << (t.repair_round == 0 ? std::string() : " (repair round " + std::to_string(t.repair_round) + ")")
              << ": " << model::to_string(t.outcome);
    if (t.latency_s) std::cout << ", " << model::format_number(*t.latency_s, 2) << " s";
    if (t.tokens.prompt || t.tokens.completion)
      std::cout << ", tokens " << (t.tokens.prompt ? std::to_string(*t.tokens.prompt) : "?") << " prompt + "
                << (t.tokens.completion ? std::to_string(*t.tokens.completion) : "?") << " answer";
    std::cout << "\n";
    const std::string& why = t.validation.empty() ? t.detail : t.validation;
    if (t.outcome != model::AttemptOutcome::valid && !why.empty())
      std::cout << "    " << why.substr(0, why.find('\n')) << "\n";
  }
}

int print_prompt(const generate::Prompt& p, bool json) {
  if (json)
    return print_json({{"ok", true},
                       {"function", p.function_name},
                       {"characters", p.characters()},
                       {"prompt", p.text()},
                       {"grammar", p.grammar},
                       {"json_schema", p.json_schema},
                       {"diagnostics", report::Json::array()}},
                      Exit::ok);
  std::cout << p.text() << "--- " << p.characters() << " characters in " << p.messages.size()
            << " messages (the paper's prompt: about 30 000); grammar " << p.grammar.size() << " characters\n";
  return Exit::ok;
}

int proposal_json(const usecase::ProposalResult& r, const std::string& repo_file, int code) {
  const auto& p = r.proposal;
  report::Json list = report::Json::array();
  for (std::size_t i = 0; i < r.offers.size(); ++i)
    list.push_back(report::proposal(usecase::proposal_view(p.candidates[i], r.offers[i].preview, r.offers[i].entry)));
  report::Json examples = report::Json::array();
  for (const auto& m : r.examples) examples.push_back(report::match(examples.size() + 1, m));
  report::Json attempts = report::Json::array();
  for (const auto& t : p.attempts) attempts.push_back(report::attempt(t, false));
  return print_json({{"repository", repo_file},
                     {"ok", r.confident()},
                     {"generator", p.generator},
                     {"contingency", report::contingency(r.contingency)},
                     {"nominal_makespan", r.nominal_makespan},
                     {"examples", examples},
                     {"confident", r.confident()},
                     {"reason", p.no_confident_reason},
                     {"notes", p.notes},
                     {"attempts", attempts},
                     {"candidates", list},
                     {"auto_approved", r.auto_approved ? report::Json(*r.auto_approved) : report::Json(nullptr)},
                     {"diagnostics", report::Json::array()}},
                    code);
}

void print_proposal(const usecase::ProposalResult& r, const ProposalArgs& a, const std::string& reviewer) {
  const auto& p = r.proposal;
  const auto& wanted = r.contingency;
  std::cout << p.generator << ": " << r.offers.size() << " candidate(s) for contingency '"
            << (wanted.name.empty() ? wanted.failed : wanted.name) << "' from " << r.examples.size()
            << " approved example(s) of " << repository_file(a.repo) << "\n";
  for (const auto& n : p.notes) std::cout << "  note: " << n << "\n";
  print_attempts(p.attempts);
  if (!r.confident()) std::cout << "no confident procedure: " << p.no_confident_reason << "\n";
  for (std::size_t i = 0; i < r.offers.size(); ++i) print_offer(i + 1, p.candidates[i], r.offers[i]);
  if (r.auto_approved)
    std::cout << "auto-approved entry " << *r.auto_approved << " (policy for simulation, reviewer '" << reviewer
              << "'; a simulated approval: only simulations reuse it)\n";
  else if (a.auto_approve &&
           std::any_of(p.candidates.begin(), p.candidates.end(),
                       [](const generate::Candidate& c) { return !c.implausible.empty(); }))
    std::cout << "nothing auto-approved: the policy never approves an implausible candidate (see the warnings)\n";
  else if (r.confident())
    std::cout << "nothing is applied until approved: mend review approve ID --cell CELL, then mend recover ... "
                 "--from-repo\n";
}

// The request the options give, for the one cell named.
std::expected<usecase::ProposalRequest, std::string> proposal_request(const ProposalArgs& a, const GlobalOptions& global) {
  auto cells = usecase::cells(a.input, usecase::CellCount::one);
  if (!cells) return std::unexpected(cells.error().message);
  usecase::ProposalRequest request{.detection = detection_request(a.detection, cells->front(), global.compat),
                                   .k = a.k,
                                   .candidates = a.candidates,
                                   .instruction = a.instruction,
                                   .auto_approve = a.auto_approve};
  auto examples = example_cells(a.example_cells);
  if (!examples) return std::unexpected(examples.error());
  request.example_cells = std::move(*examples);
  if (!a.reviewer.empty()) request.reviewer = a.reviewer;
  return request;
}

}  // namespace

void add_proposal_options(CLI::App& app, ProposalArgs& a) {
  add_cell_arguments(app, a.input, usecase::CellCount::one);
  add_detection_options(app, a.detection, "Contingency file (docs/contingency.md), one contingency");
  add_repository_option(app, a.repo);
  add_retrieval_options(app, a.k, a.candidates);
  add_example_cell_arguments(app, a.example_cells);
  app.add_flag("--auto-approve", a.auto_approve,
               "Policy for simulation: approve the best plausible candidate whose re-plan is complete, as a "
               "simulated approval that only simulations reuse (off by default: everything stays proposed for "
               "review)");
  add_reviewer_option(app, a.reviewer);
  add_json_flag(app, a.json);
  add_llm_options(app, a.llm);
  app.add_flag("--show-prompt", a.show_prompt,
               "Print the LLM prompt this contingency gives, with its size, and stop (no request is sent)");
}


int run_proposal(const ProposalArgs& a, const GlobalOptions& global, const std::string& command,
                 const generate::Generator& offline) {
  if (!a.reviewer.empty())
    if (auto refused = reviewer_problem(a.reviewer)) return report_usage(command, *refused, a.json);
  auto request = proposal_request(a, global);
  if (!request) return report_usage(command, request.error(), a.json);
  auto inputs = [&] {
    const Activity reading("reading '" + request->detection.cell.label() + "' and '" + a.detection.contingency + "'");
    return usecase::read_proposal_inputs(*request);
  }();
  if (!inputs) return report_failure(inputs.error(), command, a.repo, a.json);
  auto repo = open_repository(a.repo, Repository::Open::existing);
  if (!repo) return report_error(repository_file(a.repo), repo.error(), a.json);
  if (a.show_prompt) {
    auto asked = usecase::generator_request(*inputs, *repo);
    if (!asked) return report_failure(asked.error(), command, a.repo, a.json);
    return print_prompt(generate::build_prompt(*asked, a.format), a.json);
  }
  const Activity proposing("proposing procedures for '" + a.detection.contingency + "' on '" + request->detection.cell.label() +
                           "'");
  usecase::GeneratorChoice choice;
  if (auto configured = choice.configure(a.llm); !configured)
    return report_usage(command, configured.error().str(), a.json);
  const generate::Generator& generator = choice.generator(a.format, offline);
  announce(choice, command);
  auto result = usecase::propose(*inputs, *repo, generator);
  if (!result) return report_failure(result.error(), command, a.repo, a.json);
  const int code = result->confident() ? Exit::ok : Exit::problems;
  if (a.json) return proposal_json(*result, repository_file(a.repo), code);
  print_proposal(*result, a, request->reviewer);
  return code;
}

}  // namespace mend::cli
