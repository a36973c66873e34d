#include <mend/report/proposal.hpp>

namespace mend::report {

Json proposal(const ProposalView& p) {
  const generate::Candidate& c = p.candidate;
  Json j{{"name", c.procedure.name},
         {"code", c.code},
         {"score", c.score},
         {"valid", c.valid()},
         {"example", c.example_id},
         {"notes", c.notes},
         {"implausible", c.implausible},
         {"diagnostics", diagnostics(c.diagnostics)},
         {"entry", p.entry ? Json(*p.entry) : Json(nullptr)},
         {"recovery", p.recovery ? recovery(*p.recovery, {}) : Json(nullptr)}};
  if (!p.recovery && p.not_replanned) j["recovery_error"] = failure({}, *p.not_replanned).at("error");
  return j;
}

}  // namespace mend::report
