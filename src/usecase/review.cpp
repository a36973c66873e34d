#include <mend/procedure/validate.hpp>
#include <mend/usecase/review.hpp>

namespace mend::usecase {

Preview preview(const Moment& at, const model::Contingency& contingency, const procedure::Procedure& procedure,
                const contingency::RecoverOptions& options) {
  contingency::RecoverOptions recover = options;
  recover.nominal_makespan = at.makespan_before;
  auto what_if = contingency::recover(*at.cell, *at.state, {{contingency, procedure}}, recover);
  if (!what_if) return {std::nullopt, std::move(what_if.error())};
  return {std::move(*what_if), std::nullopt};
}

report::ProposalView proposal_view(const generate::Candidate& candidate, const Preview& preview,
                                   std::optional<repository::EntryId> entry) {
  return {candidate, preview.recovery ? &*preview.recovery : nullptr, preview.problem ? &*preview.problem : nullptr,
          entry};
}

std::expected<CheckedEdit, model::Error> check_edit(std::vector<procedure::Procedure> parsed, const std::string& edit,
                                                    const model::Contingency& reviewed, const Moment& at,
                                                    const contingency::RecoverOptions& options) {
  if (parsed.size() != 1)
    return std::unexpected(model::Error{edit + " holds " + std::to_string(parsed.size()) +
                                            " procedures; an edit is exactly one",
                                        {}, model::ErrorKind::invalid});
  CheckedEdit out{std::move(parsed.front()), {}, std::nullopt};
  // The code form carries the contingency in its header lines; an edit without them keeps the reviewed one.
  if (out.procedure.contingency.name.empty()) out.procedure.contingency = reviewed;
  if (!at.cell) return out;
  auto found = procedure::validate(out.procedure, *at.cell, at.state, options.validate);
  if (found.has_errors())
    return std::unexpected(model::Error{edit + ": the edit does not validate against cell '" + at.cell->name + "'" +
                                            (at.state ? " at the moment of detection" : ""),
                                        std::move(found), model::ErrorKind::invalid});
  out.warnings = std::move(found);
  if (!at.state) return out;
  out.preview = preview(at, reviewed, out.procedure, options);
  if (!out.preview->recovery)
    return std::unexpected(model::Error{edit + ": the edit cannot be applied at the moment of detection: " +
                                            out.preview->problem->str(),
                                        {}, model::ErrorKind::invalid});
  return out;
}

}  // namespace mend::usecase
