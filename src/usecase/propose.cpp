#include <mend/usecase/propose.hpp>

#include <mend/contingency/plausibility.hpp>
#include <mend/execute/proposal_store.hpp>
#include <mend/model/number.hpp>
#include <mend/model/text_input.hpp>
#include <mend/report/json.hpp>
#include <mend/repository/examples.hpp>

namespace mend::usecase {
namespace {

std::unexpected<Failure> usage(std::string message) {
  return std::unexpected(Failure{Failure::Kind::usage, {}, {std::move(message), {}, model::ErrorKind::unreadable}});
}

std::unexpected<Failure> in_repository(model::Error error) {
  return std::unexpected(Failure{Failure::Kind::repository, {}, std::move(error)});
}

repository::Use use_of(const ProposalRequest& request) {
  // The auto-approve policy is a simulation: it may learn from simulated approvals, and its own are simulated.
  return request.auto_approve ? repository::Use::simulation : repository::Use::real;
}

// Each candidate re-planned as a recovery would be (against one nominal plan) and checked for plausibility.
std::vector<Offer> offers(const ProposalInputs& in, generate::Proposal& proposal,
                          const contingency::RecoverOptions& options) {
  const model::Cell& cell = in.detection.cell;
  const auto ranges = contingency::cell_ranges(cell, options.nominal_makespan);
  std::vector<Offer> out;
  for (auto& c : proposal.candidates) {
    Offer o;
    if (!c.valid()) {
      o.preview.problem = model::Error{"the candidate does not validate", c.diagnostics, model::ErrorKind::invalid};
      out.push_back(std::move(o));
      continue;
    }
    auto r = contingency::recover(cell, in.detection.state, {{in.contingency, c.procedure}}, options);
    if (r) o.preview.recovery = std::move(*r);
    else o.preview.problem = std::move(r.error());
    const auto& recovery = o.preview.recovery;
    c.implausible = contingency::implausibilities(
        c.procedure, cell, ranges, in.detection.state.now,
        recovery ? std::optional(recovery->plan.schedule.makespan) : std::nullopt);
    out.push_back(std::move(o));
  }
  return out;
}

// The policy for simulation approves the first (best) stored candidate that is plausible and re-planned
// completely.
std::expected<void, model::Error> auto_approve(const ProposalInputs& in, repository::Repository& repo,
                                               ProposalResult& result) {
  for (std::size_t i = 0; i < result.offers.size(); ++i) {
    const Offer& o = result.offers[i];
    const auto& recovery = o.preview.recovery;
    if (!o.entry || !result.proposal.candidates[i].implausible.empty() || !recovery ||
        !report::complete(recovery->plan.schedule, {}))
      continue;
    const std::string reason = "auto-approve policy (simulation): best of " + std::to_string(result.offers.size()) +
                               " candidate(s), re-planned makespan " +
                               model::format_number(recovery->plan.schedule.makespan) + " s";
    auto ok = repo.approve(*o.entry, {{in.request.reviewer, reason, {}, true}, &in.detection.cell,
                                      in.detection.options.validate});
    if (!ok) return std::unexpected(ok.error());
    result.auto_approved = *o.entry;
    return {};
  }
  return {};
}

}  // namespace

std::expected<ProposalInputs, Failure> read_proposal_inputs(const ProposalRequest& request) {
  if (auto refused = model::free_text_problem(request.instruction, true))
    return usage("the instruction " + *refused + ": write it as UTF-8 text without control characters other than "
                 "tabs and line breaks");
  auto detected = read_detection_inputs(request.detection);
  if (!detected) return std::unexpected(Failure{Failure::Kind::input, detected.error().input, detected.error().error});
  if (detected->contingencies.size() != 1)
    return usage(request.detection.contingency_file + " holds " + std::to_string(detected->contingencies.size()) +
                 " contingencies; propose for one at a time");
  ProposalInputs in{.request = request, .detection = std::move(*detected), .contingency = {}, .example_cells = {}};
  in.contingency = in.detection.contingencies.front().contingency;
  for (const auto& files : request.example_cells) {
    auto loaded = load(files, request.detection.compat);
    if (!loaded) return std::unexpected(Failure{Failure::Kind::input, files.label(), loaded.error()});
    in.example_cells.push_back(std::move(*loaded));
  }
  return in;
}

std::expected<generate::Request, Failure> generator_request(const ProposalInputs& in,
                                                            const repository::Repository& repo,
                                                            std::vector<repository::Match>* matches) {
  const model::Cell& cell = in.detection.cell;
  auto found = repo.search(
      {in.contingency, cell.name, repository::signals(in.contingency, cell), in.request.k, use_of(in.request)});
  if (!found) return in_repository(found.error());
  if (matches) *matches = *found;
  return generate::Request{.cell = &cell,
                           .state = &in.detection.state,
                           .contingency = in.contingency,
                           .examples = repository::to_examples(*found),
                           .instruction = in.request.instruction,
                           .validate = in.detection.options.validate,
                           .example_cell = [&in](std::string_view name) -> const model::Cell* {
                             if (name == in.detection.cell.name) return &in.detection.cell;
                             for (const auto& c : in.example_cells)
                               if (c.cell.name == name) return &c.cell;
                             return nullptr;
                           },
                           .max_candidates = in.request.candidates};
}

std::expected<ProposalResult, Failure> propose(const ProposalInputs& in, repository::Repository& repo,
                                               const generate::Generator& generator) {
  ProposalResult result{.contingency = in.contingency};
  auto request = generator_request(in, repo, &result.examples);
  if (!request) return std::unexpected(request.error());
  auto proposal = generator.generate(*request);
  if (!proposal) return std::unexpected(Failure{Failure::Kind::input, in.request.detection.contingency_file, proposal.error()});
  result.proposal = std::move(*proposal);

  contingency::RecoverOptions options = in.detection.options;
  if (options.nominal_makespan <= 0 && !result.proposal.candidates.empty()) {
    auto nominal = contingency::plan_nominal(in.detection.cell, options.plan);
    if (!nominal) return std::unexpected(Failure{Failure::Kind::input, in.request.detection.cell.label(), nominal.error()});
    options.nominal_makespan = nominal->schedule.makespan;
  }
  result.nominal_makespan = options.nominal_makespan;
  result.offers = offers(in, result.proposal, options);

  auto stored = repo.transaction([&]() -> std::expected<void, model::Error> {
    auto entries = execute::store_proposal(repo, in.detection.cell, in.contingency, result.proposal,
                                           in.request.instruction);
    if (!entries) return std::unexpected(entries.error());
    for (std::size_t i = 0; i < entries->size(); ++i) result.offers[i].entry = (*entries)[i];
    return in.request.auto_approve ? auto_approve(in, repo, result) : std::expected<void, model::Error>{};
  });
  if (!stored) return in_repository(stored.error());
  return result;
}

}  // namespace mend::usecase
