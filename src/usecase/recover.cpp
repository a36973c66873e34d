#include <mend/usecase/recover.hpp>

#include <mend/check/check.hpp>
#include <mend/report/json.hpp>
#include <mend/repository/examples.hpp>

namespace mend::usecase {
namespace {

// A refusal names the repository's file, as its own errors do.
std::unexpected<Failure> refused(const repository::Repository& repo, std::string message) {
  return std::unexpected(Failure{Failure::Kind::repository, {},
                                 {repo.file().string() + ": " + std::move(message), {}, model::ErrorKind::invalid}});
}

std::unexpected<Failure> from_repository(model::Error error) {
  return std::unexpected(Failure{Failure::Kind::repository, {}, std::move(error)});
}

// Why an entry approved by a simulated reviewer is not applied, and how a person makes it usable.
std::string simulated_only(const repository::Entry& e) {
  const std::string id = std::to_string(e.id);
  return "entry " + id + " was approved by a simulated reviewer (" + e.review->reviewer +
         "), which serves simulations only: review it yourself (mend repo export --id " + id +
         " > FILE; mend review edit " + id + " FILE; mend review approve the new entry)";
}

// The approved entry named for a contingency, if a person approved it for this cell.
std::expected<repository::Entry, Failure> named_entry(const repository::Repository& repo, repository::EntryId id,
                                                      const model::Cell& cell) {
  auto e = repo.get(id);
  if (!e) return from_repository(e.error());
  if (e->status != repository::Status::approved)
    return refused(repo, "entry " + std::to_string(e->id) + " is " + std::string(repository::to_string(e->status)) +
                   ": only approved procedures are applied (mend review approve " + std::to_string(e->id) + ")");
  if (e->cell != cell.name)
    return refused(repo, "entry " + std::to_string(e->id) + " was approved for cell '" + e->cell + "', not '" + cell.name + "'");
  if (e->review->simulated) return refused(repo, simulated_only(*e));
  return std::move(*e);
}

// The best approved match for the same cell and category that validates in the state at detection.
std::expected<repository::Entry, Failure> best_entry(const repository::Repository& repo, const model::Contingency& c,
                                                     const DetectionInputs& in) {
  auto chosen = repository::best_approved(repo, c, in.cell, in.state, in.options.validate, repository::Use::real);
  if (!chosen) return from_repository(chosen.error());
  if (*chosen) return std::move(**chosen);
  const std::string which = "contingency '" + (c.name.empty() ? c.failed : c.name) + "'";
  // Say so when only a simulated reviewer's approval would fit: it is there, but not for real use.
  auto simulated = repository::best_approved(repo, c, in.cell, in.state, in.options.validate, repository::Use::simulation);
  if (!simulated) return from_repository(simulated.error());
  if (*simulated) return refused(repo, "no approved procedure for " + which + " fits; " + simulated_only(**simulated));
  return refused(repo, "no approved procedure for " + which + " fits cell '" + in.cell.name +
                 "' (same cell and category, shared words, valid now): propose one with mend propose and approve "
                 "it, or name one with --entry ID");
}

// Each contingency with the procedure of its approved entry; `chosen` says which entries they were.
std::expected<RecoveryInputs, Failure> approved_handlings(DetectionInputs in, const repository::Repository& repo,
                                                          const std::vector<repository::EntryId>& named,
                                                          std::vector<std::string>& chosen) {
  if (!named.empty() && named.size() != in.contingencies.size())
    return refused(repo, std::to_string(named.size()) + " --entry for " + std::to_string(in.contingencies.size()) +
                   " contingencies: give one per contingency, in the contingency file's order");
  RecoveryInputs out{.cell = {}, .state = {}, .handlings = {}, .options = in.options};
  for (std::size_t i = 0; i < in.contingencies.size(); ++i) {
    const auto& c = in.contingencies[i].contingency;
    auto e = named.empty() ? best_entry(repo, c, in) : named_entry(repo, named[i], in.cell);
    if (!e) return std::unexpected(e.error());
    out.handlings.push_back({c, e->procedure});
    chosen.push_back("procedure from entry " + std::to_string(e->id) + " (" + e->procedure.name + "), approved by " +
                     e->review->reviewer + " at " + e->review->time);
  }
  out.cell = std::move(in.cell);
  out.state = std::move(in.state);
  return out;
}

std::expected<RecoveryInputs, Failure> read_inputs(const RecoverRequest& request, const repository::Repository* repo,
                                                   std::vector<std::string>& chosen) {
  auto as_failure = [](InputFailure f) { return std::unexpected(Failure{Failure::Kind::input, f.input, f.error}); };
  if (!request.from_repository) {
    auto in = read_recovery_inputs(request.inputs);
    if (!in) return as_failure(in.error());
    return std::move(*in);
  }
  auto detected = read_detection_inputs(request.inputs);
  if (!detected) return as_failure(detected.error());
  if (!repo)
    return std::unexpected(Failure{Failure::Kind::usage, {},
                                   {"no repository to take the procedures from", {}, model::ErrorKind::unreadable}});
  return approved_handlings(std::move(*detected), *repo, request.entries, chosen);
}

}  // namespace

bool RecoverResult::complete() const { return report::complete(recovery.plan.schedule, checked); }

std::expected<RecoverResult, Failure> recover(const RecoverRequest& request, const repository::Repository* repo) {
  std::vector<std::string> chosen;
  auto in = read_inputs(request, repo, chosen);
  if (!in) return std::unexpected(in.error());
  auto r = contingency::recover(in->cell, in->state, in->handlings, in->options);
  if (!r) {
    if (request.from_repository) return from_repository(r.error());
    return std::unexpected(Failure{Failure::Kind::input, request.inputs.procedure_file, r.error()});
  }
  r->notes.insert(r->notes.begin(), chosen.begin(), chosen.end());
  RecoverResult result{.recovery = std::move(*r), .checked = {}, .contingencies = in->handlings.size(),
                       .title = in->cell.name + " after " + in->handlings.front().contingency.name};
  result.checked = check::check_schedule(result.recovery.cell, result.recovery.state, result.recovery.plan.schedule);
  return result;
}

}  // namespace mend::usecase
