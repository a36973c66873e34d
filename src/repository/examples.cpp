#include <mend/repository/examples.hpp>

namespace mend::repository {

generate::Example to_example(const Entry& e) {
  return {"entry " + std::to_string(e.id), e.cell, e.procedure.contingency, e.code, std::string(to_string(e.source))};
}

std::vector<generate::Example> to_examples(const std::vector<Match>& matches) {
  std::vector<generate::Example> out;
  for (const auto& m : matches) out.push_back(to_example(m.entry));
  return out;
}

std::expected<Proposal, model::Error> to_proposal(const generate::Example& example, const Signals& signals) {
  auto procedure = generate::parse_example(example);
  if (!procedure) return std::unexpected(procedure.error());
  const auto source = parse_source(example.source);
  if (!source)
    return std::unexpected(model::Error{example.id + ": unknown source '" + model::excerpt(example.source) +
                                            "': use one of " + source_names(),
                                        {}, model::ErrorKind::invalid});
  return Proposal{std::move(*procedure), example.cell, *source, signals, {}};
}

std::expected<std::optional<Entry>, model::Error> best_approved(const Repository& repo,
                                                               const model::Contingency& contingency,
                                                               const model::Cell& cell,
                                                               const model::ExecutionState& state,
                                                               const procedure::ValidateOptions& options, Use use) {
  auto found = repo.search({contingency, cell.name, signals(contingency, cell), 20, use});
  if (!found) return std::unexpected(found.error());
  for (auto& m : *found)
    if (m.same_cell && m.text > 0 && (!contingency.category || m.same_category) &&
        !procedure::validate(m.entry.procedure, cell, &state, options).has_errors())
      return std::optional<Entry>(std::move(m.entry));
  return std::optional<Entry>();
}

}  // namespace mend::repository
