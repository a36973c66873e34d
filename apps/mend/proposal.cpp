#include "proposal.hpp"

#include "detection_request.hpp"

#include "activity.hpp"
#include "cell_arguments.hpp"
#include "output.hpp"
#include "repository_arguments.hpp"
#include "seconds_option.hpp"

#include <mend/contingency/plausibility.hpp>
#include <mend/contingency/recover.hpp>
#include <mend/usecase/recovery_input.hpp>
#include <mend/model/number.hpp>
#include <mend/model/text_input.hpp>
#include <mend/report/repository.hpp>
#include <mend/report/text.hpp>
#include <mend/repository/examples.hpp>

#include <algorithm>
#include <iostream>

namespace mend::cli {
namespace {

using repository::Repository;

// What re-planning with a candidate gives, or why it could not be re-planned.
struct Outcome {
  std::optional<contingency::Recovery> recovery;
  std::string error;
};

struct Offer {
  const generate::Candidate* candidate = nullptr;
  Outcome outcome;
  std::optional<repository::EntryId> entry;  // stored as proposed (valid candidates only)
  std::vector<std::string> implausible;      // plausibility findings against the cell (valid candidates only)
};

void print_offer(std::size_t rank, const Offer& o) {
  const auto& c = *o.candidate;
  std::cout << rank << ". " << (o.entry ? "entry " + std::to_string(*o.entry) + " (proposed)" : std::string("not stored"))
            << "  " << c.procedure.name << "  score " << model::format_number(c.score, 2)
            << (c.example_id.empty() ? std::string() : "  adapted from " + c.example_id) << "\n";
  for (const auto& n : c.notes) std::cout << "   note: " << n << "\n";
  std::cout << c.diagnostics.str();
  for (const auto& f : o.implausible) std::cout << "   WARNING: " << f << "\n";
  if (!o.outcome.recovery) {
    std::cout << "   not re-planned: " << o.outcome.error << "\n";
    return;
  }
  const auto& r = *o.outcome.recovery;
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

report::Json offer_json(std::size_t rank, const Offer& o) {
  const auto& c = *o.candidate;
  report::Json out{{"rank", rank},
                   {"entry", o.entry ? report::Json(*o.entry) : report::Json(nullptr)},
                   {"name", c.procedure.name},
                   {"score", c.score},
                   {"valid", c.valid()},
                   {"example", c.example_id},
                   {"notes", c.notes},
                   {"implausible", o.implausible},
                   {"code", c.code},
                   {"diagnostics", report::diagnostics(c.diagnostics)}};
  if (o.outcome.recovery) {
    const auto& r = *o.outcome.recovery;
    out["diff"] = report::diff(r.diffs.front());
    out["makespan"] = r.plan.schedule.makespan;
    out["delta"] = r.delta();
    out["status"] = std::string(schedule::to_string(r.plan.schedule.status));
    out["undo"] = r.undo.size();
    out["redo"] = r.redo.size();
  } else {
    out["replan_error"] = o.outcome.error;
  }
  return out;
}

}  // namespace

void add_proposal_options(CLI::App& app, ProposalArgs& a) {
  add_cell_arguments(app, a.input, usecase::CellCount::one);
  app.add_option("--contingency", a.contingency, "Contingency file (docs/contingency.md), one contingency")->required();
  app.add_option("--state", a.state, "Execution state at detection (docs/state-format.md)");
  app.add_option("--at", a.at, "Instead of --state: the detection time; the state is read off the nominal plan")
      ->check(seconds_option(0));
  app.add_option("--nominal", a.nominal, "With --at: the nominal schedule to read the state off");
  app.add_option("--rules", a.rules, "Rules file for cells in the authors' format (docs/contingency.md)");
  add_repository_option(app, a.repo);
  app.add_option("-k", a.k, "How many approved procedures to retrieve as examples")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  app.add_option("--candidates", a.candidates, "How many candidates to offer at most")
      ->check(CLI::Range(1, 20))
      ->capture_default_str();
  app.add_option("--example-cell", a.example_cells,
                 "The cell file of examples written for another cell (their agents are mapped by kind and station)");
  app.add_flag("--auto-approve", a.auto_approve,
               "Policy for simulation: approve the best plausible candidate whose re-plan is complete, as a "
               "simulated approval that only simulations reuse (off by default: everything stays proposed for "
               "review)");
  add_reviewer_option(app, a.reviewer);
  app.add_option("--time-limit", a.time_limit, "Planner time limit per candidate, seconds")
      ->check(seconds_option(0, 1e6))
      ->capture_default_str();
  app.add_option("--seed", a.seed, "Planner seed")->capture_default_str();
  app.add_flag("--json", a.json, "Print the result as one JSON object");
  add_llm_options(app, a.llm);
  app.add_flag("--show-prompt", a.show_prompt,
               "Print the LLM prompt this contingency gives, with its size, and stop (no request is sent)");
}

int run_proposal(const ProposalArgs& a, const GlobalOptions& global, const std::string& command,
                 const generate::Generator& offline) {
  if (!a.reviewer.empty())
    if (auto refused = reviewer_problem(a.reviewer)) return report_usage(command, *refused, a.json);
  // The instruction is stored with the attempts it leads to.
  if (auto refused = model::free_text_problem(a.instruction, true))
    return report_usage(command, "the instruction " + *refused + ": write it as UTF-8 text without control characters "
                                 "other than tabs and line breaks",
                        a.json);
  auto cells = usecase::cells(a.input, usecase::CellCount::one);
  if (!cells) return report_usage(command, cells.error().message, a.json);
  const usecase::RecoveryRequest request = detection_request(a, cells->front(), global.compat);
  auto inputs = [&] {
    const Activity reading("reading '" + request.cell.label() + "' and '" + a.contingency + "'");
    return usecase::read_detection_inputs(request);
  }();
  if (!inputs) return report_error(inputs.error().input, inputs.error().error, a.json);
  if (inputs->contingencies.size() != 1)
    return report_usage(command,
                        a.contingency + " holds " + std::to_string(inputs->contingencies.size()) +
                            " contingencies; propose for one at a time",
                        a.json);
  const model::Cell& cell = inputs->cell;
  const model::Contingency& wanted = inputs->contingencies.front().contingency;
  auto example_cells = load_cells(a.example_cells, global.compat);
  if (!example_cells) return report_error(example_cells.error().first, example_cells.error().second, a.json);
  const std::string reviewer = a.reviewer.empty() ? "auto-approve policy" : a.reviewer;

  auto repo = open_repository(a.repo, Repository::Open::existing);
  if (!repo) return report_error(repository_file(a.repo), repo.error(), a.json);
  const auto signals = repository::signals(wanted, cell);
  // The auto-approve policy is a simulation: it may learn from simulated approvals, and its own are simulated.
  const auto use = a.auto_approve ? repository::Use::simulation : repository::Use::real;
  auto matches = repo->search({wanted, cell.name, signals, a.k, use});
  if (!matches) return report_error(repository_file(a.repo), matches.error(), a.json);

  generate::Request req{.cell = &cell,
                        .state = &inputs->state,
                        .contingency = wanted,
                        .examples = repository::to_examples(*matches),
                        .instruction = a.instruction,
                        .validate = inputs->options.validate,
                        .example_cell = [&](std::string_view name) -> const model::Cell* {
                          if (name == cell.name) return &cell;
                          const auto* c = cell_named(*example_cells, std::string(name));
                          return c ? &c->loaded.cell : nullptr;
                        },
                        .max_candidates = a.candidates};
  if (a.show_prompt) return print_prompt(generate::build_prompt(req, a.format), a.json);

  const Activity proposing("proposing procedures for '" + a.contingency + "' on '" + request.cell.label() + "'");
  usecase::GeneratorChoice choice;
  if (auto configured = choice.configure(a.llm); !configured)
    return report_usage(command, configured.error().str(), a.json);
  const generate::Generator& generator = choice.generator(a.format, offline);
  announce(choice, command);
  auto proposal = generator.generate(req);
  if (!proposal) return report_error(a.contingency, proposal.error(), a.json);

  // Each candidate re-planned as `mend recover` would (against one nominal plan), then all stored in one
  // transaction.
  contingency::RecoverOptions options = inputs->options;
  if (options.nominal_makespan <= 0 && !proposal->candidates.empty()) {
    auto nominal = contingency::plan_nominal(cell, options.plan);
    if (!nominal) return report_error(request.cell.label(), nominal.error(), a.json);
    options.nominal_makespan = nominal->schedule.makespan;
  }
  std::vector<Offer> offers;
  const auto ranges = contingency::cell_ranges(cell, options.nominal_makespan);
  for (const auto& c : proposal->candidates) {
    Offer o{&c, {}, {}, {}};
    if (c.valid()) {
      auto r = contingency::recover(cell, inputs->state, {{wanted, c.procedure}}, options);
      if (r) o.outcome.recovery = std::move(*r);
      else o.outcome.error = r.error().message;
      o.implausible = contingency::implausibilities(
          c.procedure, cell, ranges, inputs->state.now,
          o.outcome.recovery ? std::optional(o.outcome.recovery->plan.schedule.makespan) : std::nullopt);
    } else {
      o.outcome.error = "the candidate does not validate";
    }
    offers.push_back(std::move(o));
  }
  const auto source = repository::parse_source(proposal->generator).value_or(repository::Source::human);
  std::optional<repository::EntryId> approved;
  // Every attempt is kept, in the order made: those that produced no stored candidate on their own, then each
  // stored candidate with the attempt that produced it (the first candidate of an answer keeps it).
  std::vector<const generate::Candidate*> owner(proposal->attempts.size(), nullptr);
  for (const auto& o : offers)
    if (o.candidate->valid() && o.candidate->attempt && !owner[*o.candidate->attempt])
      owner[*o.candidate->attempt] = o.candidate;
  auto attempts_of = [&](const generate::Candidate& c) -> std::vector<model::Attempt> {
    if (!c.attempt) return {generate::candidate_attempt(*proposal, c, a.instruction)};
    if (owner[*c.attempt] != &c) return {};
    return {proposal->attempts[*c.attempt]};
  };
  const Activity storing("storing the candidates in '" + repository_file(a.repo) + "'");
  auto stored = repo->transaction([&]() -> std::expected<void, model::Error> {
    std::vector<model::Attempt> unowned;
    for (std::size_t i = 0; i < owner.size(); ++i)
      if (!owner[i]) unowned.push_back(proposal->attempts[i]);
    if (!unowned.empty())
      if (auto recorded = repo->record_attempts(cell.name, wanted, unowned); !recorded) return recorded;
    if (offers.empty())
      if (auto recorded = repo->record_attempts(cell.name, wanted,
                                                {{.generator = proposal->generator,
                                                  .prompt = a.instruction,
                                                  .outcome = model::AttemptOutcome::no_candidate,
                                                  .detail = proposal->no_confident_reason}});
          !recorded)
        return recorded;
    for (auto& o : offers) {
      const auto attempts = attempts_of(*o.candidate);
      if (!o.candidate->valid()) {
        if (attempts.empty()) continue;
        if (auto recorded = repo->record_attempts(cell.name, wanted, attempts); !recorded) return recorded;
        continue;
      }
      auto id = repo->propose({o.candidate->procedure, cell.name, source, signals, {}}, attempts);
      if (!id) return std::unexpected(id.error());
      o.entry = *id;
      const bool complete = o.outcome.recovery && report::complete(o.outcome.recovery->plan.schedule, {});
      if (a.auto_approve && !approved && complete && o.implausible.empty()) {
        const std::string reason = "auto-approve policy (simulation): best of " + std::to_string(offers.size()) +
                                   " candidate(s), re-planned makespan " +
                                   model::format_number(o.outcome.recovery->plan.schedule.makespan) + " s";
        auto ok = repo->approve(*id, {{reviewer, reason, {}, true}, &cell, inputs->options.validate});
        if (!ok) return std::unexpected(ok.error());
        approved = *id;
      }
    }
    return {};
  });
  if (!stored) return report_error(repository_file(a.repo), stored.error(), a.json);

  const int code = proposal->confident() ? Exit::ok : Exit::problems;
  if (a.json) {
    report::Json list = report::Json::array();
    for (std::size_t i = 0; i < offers.size(); ++i) list.push_back(offer_json(i + 1, offers[i]));
    report::Json examples = report::Json::array();
    for (const auto& m : *matches) examples.push_back(report::match(examples.size() + 1, m));
    report::Json attempts = report::Json::array();
    for (const auto& t : proposal->attempts) attempts.push_back(report::attempt(t, false));
    return print_json({{"repository", repository_file(a.repo)},
                       {"ok", proposal->confident()},
                       {"generator", proposal->generator},
                       {"contingency", report::contingency(wanted)},
                       {"nominal_makespan", options.nominal_makespan},
                       {"examples", examples},
                       {"confident", proposal->confident()},
                       {"reason", proposal->no_confident_reason},
                       {"notes", proposal->notes},
                       {"attempts", attempts},
                       {"candidates", list},
                       {"auto_approved", approved ? report::Json(*approved) : report::Json(nullptr)},
                       {"diagnostics", report::Json::array()}},
                      code);
  }
  std::cout << proposal->generator << ": " << offers.size() << " candidate(s) for contingency '"
            << (wanted.name.empty() ? wanted.failed : wanted.name) << "' from " << matches->size()
            << " approved example(s) of " << repository_file(a.repo) << "\n";
  for (const auto& n : proposal->notes) std::cout << "  note: " << n << "\n";
  print_attempts(proposal->attempts);
  if (!proposal->confident()) std::cout << "no confident procedure: " << proposal->no_confident_reason << "\n";
  for (std::size_t i = 0; i < offers.size(); ++i) print_offer(i + 1, offers[i]);
  if (approved)
    std::cout << "auto-approved entry " << *approved << " (policy for simulation, reviewer '" << reviewer
              << "'; a simulated approval: only simulations reuse it)\n";
  else if (a.auto_approve && std::any_of(offers.begin(), offers.end(), [](const Offer& o) { return !o.implausible.empty(); }))
    std::cout << "nothing auto-approved: the policy never approves an implausible candidate (see the warnings)\n";
  else if (proposal->confident())
    std::cout << "nothing is applied until approved: mend review approve ID --cell CELL, then mend recover ... "
                 "--from-repo\n";
  return code;
}

}  // namespace mend::cli
