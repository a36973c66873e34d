#include <mend/execute/pipeline.hpp>
#include <mend/model/number.hpp>
#include <mend/repository/examples.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>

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

}  // namespace

RepositoryPipeline::RepositoryPipeline(repository::Repository& repo, const generate::Generator& generator,
                                       const generate::Generator& instruction_reader, PipelineOptions options)
    : repo_(repo), generator_(generator), instruction_reader_(instruction_reader), options_(std::move(options)),
      rng_(options_.seed) {}

Procure RepositoryPipeline::procure() {
  return [this](const model::Cell& cell, const model::ExecutionState& state, const model::Contingency& c,
                const std::string& instruction) { return (*this)(cell, state, c, instruction); };
}

std::expected<Approval, model::Error> RepositoryPipeline::operator()(const model::Cell& cell,
                                                                     const model::ExecutionState& state,
                                                                     const model::Contingency& contingency,
                                                                     const std::string& instruction) {
  if (instruction.empty()) {
    auto approved = repository::best_approved(repo_, contingency, cell, state, options_.validate);
    if (!approved) return std::unexpected(approved.error());
    if (*approved && same_contingency((*approved)->procedure.contingency, contingency))
      return Approval{(*approved)->procedure, 0,
                      "approved entry " + std::to_string((*approved)->id) +
                          ((*approved)->review ? " (" + (*approved)->review->reviewer + ")" : std::string())};
  }
  const auto signals = repository::signals(contingency, cell);
  auto matches = repo_.search({contingency, cell.name, signals, options_.k});
  if (!matches) return std::unexpected(matches.error());
  const generate::Generator& generator = instruction.empty() ? generator_ : instruction_reader_;
  generate::Request request{.cell = &cell,
                            .state = &state,
                            .contingency = contingency,
                            .examples = repository::to_examples(*matches),
                            .instruction = instruction,
                            .validate = options_.validate,
                            .example_cell = [&](std::string_view name) { return name == cell.name ? &cell : nullptr; },
                            .max_candidates = 3};
  auto proposal = generator.generate(request);
  if (!proposal) return std::unexpected(proposal.error());
  const auto best = std::find_if(proposal->candidates.begin(), proposal->candidates.end(),
                                 [](const generate::Candidate& c) { return c.valid(); });
  if (best == proposal->candidates.end()) {
    auto recorded = repo_.record_attempts(cell.name, contingency,
                                          {{.generator = proposal->generator,
                                            .prompt = instruction,
                                            .outcome = model::AttemptOutcome::no_candidate,
                                            .detail = proposal->no_confident_reason}});
    if (!recorded) return std::unexpected(recorded.error());
    model::Error e;
    e.kind = model::ErrorKind::invalid;
    e.message = proposal->generator + " found no confident procedure: " + proposal->no_confident_reason;
    return std::unexpected(std::move(e));
  }
  const ReviewDelay& r = options_.review;
  const double delay = std::min(r.cap_s, std::lognormal_distribution<double>(std::log(r.median_s), r.sigma)(rng_));
  const std::string reason = "simulated review: " + model::format_number(delay, 1) + " s (lognormal, median " +
                             model::format_number(r.median_s) + " s, sigma " + model::format_number(r.sigma) +
                             ", capped at " + model::format_number(r.cap_s) + " s)";
  const auto source = repository::parse_source(proposal->generator).value_or(repository::Source::human);
  std::optional<repository::EntryId> entry;
  auto stored = repo_.transaction([&]() -> std::expected<void, model::Error> {
    std::vector<model::Attempt> others;  // LLM requests that did not give the chosen candidate
    for (std::size_t i = 0; i < proposal->attempts.size(); ++i)
      if (best->attempt != i) others.push_back(proposal->attempts[i]);
    if (!others.empty())
      if (auto kept = repo_.record_attempts(cell.name, contingency, others); !kept) return kept;
    auto id = repo_.propose({best->procedure, cell.name, source, signals, {}},
                            {generate::candidate_attempt(*proposal, *best, instruction)});
    if (!id) return std::unexpected(id.error());
    auto ok = repo_.approve(*id, {{options_.reviewer, reason, {}}, &cell, options_.validate});
    if (!ok) return std::unexpected(ok.error());
    entry = *id;
    return {};
  });
  if (!stored) return std::unexpected(stored.error());
  return Approval{best->procedure, delay,
                  proposal->generator + " as entry " + std::to_string(*entry) + ", approved by " + options_.reviewer +
                      " after " + model::format_number(delay, 1) + " s"};
}

}  // namespace mend::execute
