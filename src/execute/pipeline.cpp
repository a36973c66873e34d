#include <mend/contingency/plausibility.hpp>
#include <mend/execute/pipeline.hpp>
#include <mend/execute/proposal_store.hpp>
#include <mend/model/number.hpp>
#include <mend/model/seed.hpp>
#include <mend/repository/examples.hpp>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <istream>
#include <ostream>
#include <random>
#include <utility>

namespace mend::execute {
namespace {

std::string normalised(std::string_view name) {
  std::string out;
  for (char c : name) out += (c == '_' || c == '-') ? ' ' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// Whether a stored procedure was written for this very contingency (its name, or its failed node and
// category): only then is it applied without review. A procedure for a like contingency is a generator's
// example, not an answer.
bool same_contingency(const model::Contingency& stored, const model::Contingency& wanted) {
  if (!stored.name.empty() && normalised(stored.name) == normalised(wanted.name)) return true;
  return !stored.failed.empty() && stored.failed == wanted.failed && stored.category == wanted.category;
}

// Ctrl-C came before what the pipeline found was stored: nothing of it is kept, the resumed run asks again.
model::Error cancelled() {
  model::Error e;
  e.kind = model::ErrorKind::invalid;
  e.message = "interrupted before the answer was stored";
  return e;
}

constexpr std::pair<ApprovalRoute, std::string_view> approval_routes[] = {{ApprovalRoute::repository, "repository"},
                                                                          {ApprovalRoute::generated, "generated"},
                                                                          {ApprovalRoute::edited, "edited"},
                                                                          {ApprovalRoute::instruction, "instruction"}};

}  // namespace

std::string_view to_string(ApprovalRoute route) {
  for (const auto& [r, name] : approval_routes)
    if (r == route) return name;
  return "unknown";
}

std::optional<ApprovalRoute> parse_approval_route(std::string_view name) {
  for (const auto& [r, known] : approval_routes)
    if (known == name) return r;
  return std::nullopt;
}

RepositoryPipeline::RepositoryPipeline(repository::Repository& repo, const generate::Generator& generator,
                                       const generate::Generator& instruction_reader, PipelineOptions options)
    : repo_(repo), generator_(generator), instruction_reader_(instruction_reader), options_(std::move(options)) {}

std::expected<generate::Request, model::Error> RepositoryPipeline::request(const model::Cell& cell,
                                                                         const model::ExecutionState& state,
                                                                         const model::Contingency& contingency,
                                                                         const std::string& instruction) const {
  auto matches =
      repo_.search({contingency, cell.name, repository::signals(contingency, cell), options_.k, options_.use});
  if (!matches) return std::unexpected(matches.error());
  return generate::Request{.cell = &cell,
                           .state = &state,
                           .contingency = contingency,
                           .examples = repository::to_examples(*matches),
                           .instruction = instruction,
                           .validate = options_.validate,
                           .example_cell = [&cell](std::string_view name) { return name == cell.name ? &cell : nullptr; },
                           .max_candidates = options_.candidates};
}

Procure RepositoryPipeline::procure() {
  return [this](const model::Cell& cell, const model::ExecutionState& state, const model::Contingency& c,
                const std::string& instruction) { return (*this)(cell, state, c, instruction); };
}

std::expected<Approval, model::Error> RepositoryPipeline::operator()(const model::Cell& cell,
                                                                     const model::ExecutionState& state,
                                                                     const model::Contingency& contingency,
                                                                     const std::string& instruction) {
  // Candidates and simulated approvals are measured against the cell's nominal plan, planned once when needed
  // (check_plausibility plans it while nominal_makespan is 0).
  contingency::RecoverOptions plausible{.plan = options_.plan, .validate = options_.validate};
  auto implausible = [&](const procedure::Procedure& p) {
    if (plausible.nominal_makespan <= 0)
      if (auto nominal = contingency::plan_nominal(cell, options_.plan); nominal)
        plausible.nominal_makespan = nominal->schedule.makespan;
    return contingency::check_plausibility(cell, state, contingency, p, plausible);
  };
  if (instruction.empty()) {
    auto approved = repository::best_approved(repo_, contingency, cell, state, options_.validate, options_.use);
    if (!approved) return std::unexpected(approved.error());
    // A person's approval stands; a simulated one (a simulation's own) is applied only while plausible.
    if (*approved && same_contingency((*approved)->procedure.contingency, contingency) &&
        !((*approved)->review->simulated && !implausible((*approved)->procedure).empty())) {
      Approval taken{(*approved)->procedure, 0,
                     "approved entry " + std::to_string((*approved)->id) + " (" + (*approved)->review->reviewer +
                         ((*approved)->review->simulated ? ", simulated" : "") + ")",
                     ApprovalRoute::repository};
      if (options_.on_approval)
        if (auto logged = options_.on_approval(taken); !logged) return std::unexpected(logged.error());
      return taken;
    }
  }
  auto request_made = request(cell, state, contingency, instruction);
  if (!request_made) return std::unexpected(request_made.error());
  const generate::Generator& generator = instruction.empty() ? generator_ : instruction_reader_;
  const generate::Request& asked = *request_made;
  auto proposal = generator.generate(asked);
  if (!proposal) return std::unexpected(proposal.error());
  ProposalStore store(repo_, cell, contingency, *proposal, instruction);
  std::vector<std::size_t> valid;
  for (std::size_t i = 0; i < proposal->candidates.size(); ++i)
    if (proposal->candidates[i].valid()) valid.push_back(i);
  if (valid.empty()) {
    if (options_.cancel && options_.cancel->load()) return std::unexpected(cancelled());
    if (auto recorded = repo_.transaction([&] { return store.store_attempts(); }); !recorded)
      return std::unexpected(recorded.error());
    model::Error e;
    e.kind = model::ErrorKind::invalid;
    e.message = proposal->generator + " found no confident procedure: " + proposal->no_confident_reason;
    return std::unexpected(std::move(e));
  }

  // The reviewer sees the candidates best first until one is approved; each is stored with its verdict.
  double waited = 0;
  std::string refusals;
  for (const std::size_t index : valid) {
    generate::Candidate checked = proposal->candidates[index];
    checked.implausible = implausible(checked.procedure);
    const generate::Candidate* c = &checked;
    const Verdict v = options_.reviewer(*c, contingency);
    waited += v.delay_s;
    std::optional<repository::EntryId> entry, edit;
    std::optional<Approval> approval;
    // The review ran outside any transaction (it may take minutes); what it decided is stored in one.
    auto stored = repo_.transaction([&]() -> std::expected<void, model::Error> {
      if (options_.cancel && options_.cancel->load()) return std::unexpected(cancelled());
      if (auto kept = store.store_attempts(); !kept) return kept;
      auto id = store.propose(index);
      if (!id) return std::unexpected(id.error());
      entry = *id;
      const repository::Review review{v.reviewer, v.reason, {}, v.simulated};
      if (!v.approve) return repo_.reject(*id, review);
      if (auto kept = store.store_unproposed(); !kept) return kept;
      if (v.edited) {
        // The candidate stays as proposed; approving its edit supersedes it, so both are kept.
        auto edit_id = repo_.propose(
            {*v.edited, cell.name, repository::Source::human, repository::signals(v.edited->contingency, cell), *id});
        if (!edit_id) return std::unexpected(edit_id.error());
        edit = *edit_id;
      }
      auto ok = repo_.approve(edit.value_or(*id), {review, &cell, options_.validate});
      if (!ok) return std::unexpected(ok.error());
      approval = Approval{v.edited.value_or(c->procedure), waited,
                          proposal->generator + " as entry " + std::to_string(*id) +
                              (edit ? ", edited by " + v.reviewer + " as entry " + std::to_string(*edit) + " and approved"
                                    : ", approved by " + v.reviewer) +
                              " after " + model::format_number(waited, 1) + " s",
                          edit ? ApprovalRoute::edited
                               : instruction.empty() ? ApprovalRoute::generated : ApprovalRoute::instruction};
      return options_.on_approval ? options_.on_approval(*approval) : std::expected<void, model::Error>{};
    });
    if (!stored) return std::unexpected(stored.error());
    if (approval) return std::move(*approval);
    refusals += (refusals.empty() ? "" : "; ") + ("entry " + std::to_string(*entry) + ": " + v.reason);
  }
  model::Error e;
  e.kind = model::ErrorKind::invalid;
  e.message = "every candidate was rejected (" + refusals + ")";
  return std::unexpected(std::move(e));
}

Reviewer simulated_reviewer(ReviewDelay delay, std::string name, std::uint64_t seed) {
  return [delay, name = std::move(name), seed](const generate::Candidate& c, const model::Contingency& contingency) {
    std::mt19937_64 rng(model::text_seed(seed, contingency.name + '\n' + contingency.failed + '\n' + c.code));
    const double s = std::min(delay.cap_s, std::lognormal_distribution<double>(std::log(delay.median_s), delay.sigma)(rng));
    const std::string model_text = "simulated review: " + model::format_number(s, 1) + " s (lognormal, median " +
                                   model::format_number(delay.median_s) + " s, sigma " +
                                   model::format_number(delay.sigma) + ", capped at " +
                                   model::format_number(delay.cap_s) + " s)";
    if (!c.implausible.empty()) {
      std::string why;
      for (const auto& f : c.implausible) why += (why.empty() ? "" : "; ") + f;
      return Verdict{.approve = false, .reviewer = name, .reason = "rejected as implausible: " + why + " (" + model_text + ")",
                     .delay_s = s, .simulated = true};
    }
    return Verdict{.approve = true, .reviewer = name, .reason = model_text, .delay_s = s, .simulated = true};
  };
}

Reviewer terminal_reviewer(std::istream& in, std::ostream& out, std::string name) {
  return [&in, &out, name = std::move(name)](const generate::Candidate& c, const model::Contingency& contingency) {
    out << "\n== review: a procedure for contingency '" << contingency.name << "' (score "
        << model::format_number(c.score, 2) << ")\n";
    for (const auto& n : c.notes) out << "   note: " << n << "\n";
    for (const auto& f : c.implausible) out << "   WARNING: " << f << "\n";
    if (!c.implausible.empty()) out << "   (approve only if you know the cell needs this)\n";
    out << c.code << "approve it? [y/N, or a reason to reject] " << std::flush;
    const auto asked = std::chrono::steady_clock::now();
    std::string answer;
    // A reason is stored with the rejection: one the repository would refuse is asked for again.
    bool read = static_cast<bool>(std::getline(in, answer));
    while (read) {
      const auto problem = repository::stored_text_problem(answer, repository::FreeText::reason);
      if (!problem) break;
      out << "that reason " << *problem
          << ": type it again as UTF-8 text without control characters [y/N, or a reason to reject] " << std::flush;
      read = static_cast<bool>(std::getline(in, answer));
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - asked).count();
    const bool yes = answer == "y" || answer == "Y" || answer == "yes";
    return Verdict{yes, name,
                   yes ? "approved at the terminal after " + model::format_number(s, 1) + " s"
                       : (!read ? "no answer (end of input)" : answer.empty() || answer == "n" ? "rejected at the terminal" : answer),
                   s};
  };
}

}  // namespace mend::execute
