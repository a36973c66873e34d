#include <mend/generate/generator.hpp>
#include <mend/procedure/syntax.hpp>

#include <algorithm>

namespace mend::generate {

std::string_view to_string(Source source) {
  switch (source) {
    case Source::case_based: return "case-based";
    case Source::llm_code: return "llm-code";
    case Source::llm_tree: return "llm-tree";
    case Source::llm_language: return "llm-language";
    case Source::instruction: return "instruction";
  }
  return "case-based";
}

std::expected<void, model::Error> check_request(const Request& request) {
  model::Error e;
  e.kind = model::ErrorKind::invalid;
  if (!request.cell) {
    e.message = "no cell given: a procedure is generated for a cell";
    return std::unexpected(std::move(e));
  }
  const model::Cell& cell = *request.cell;
  const model::Contingency& c = request.contingency;
  if (!c.failed.empty() && !cell.find_node(c.failed))
    e.details.error("unknown-node", "contingency.failed names '" + c.failed + "', which is not a node of cell '" +
                                        cell.name + "'",
                    {}, {}, "name the task or subtree where the contingency was detected");
  if (!c.agent.empty() && !cell.find_agent(c.agent))
    e.details.error("unknown-agent", "contingency.agent names '" + c.agent + "', which is not an agent of cell '" +
                                         cell.name + "'",
                    {}, {}, "name one of the cell's agents, or leave the field out");
  if (!c.part.empty() && !cell.find_part(c.part))
    e.details.error("unknown-part", "contingency.part names '" + c.part + "', which is not a part of cell '" +
                                        cell.name + "'",
                    {}, {}, "name one of the cell's parts, or leave the field out");
  if (e.details.has_errors()) {
    e.message = "the contingency does not fit cell '" + cell.name + "'";
    return std::unexpected(std::move(e));
  }
  return {};
}

Candidate make_candidate(procedure::Procedure procedure, const Request& request, double score,
                         std::vector<std::string> notes, std::string example_id) {
  Candidate c;
  c.diagnostics = procedure::validate(procedure, *request.cell, request.state, request.validate);
  c.code = procedure::print_code({procedure});
  c.procedure = std::move(procedure);
  c.score = std::clamp(score, 0.0, 1.0);
  c.notes = std::move(notes);
  c.example_id = std::move(example_id);
  return c;
}

model::Attempt candidate_attempt(const Proposal& proposal, const Candidate& c, const std::string& prompt) {
  if (c.attempt && *c.attempt < proposal.attempts.size()) return proposal.attempts[*c.attempt];
  std::string notes;
  for (const auto& n : c.notes) notes += (notes.empty() ? "" : "; ") + n;
  return {.generator = proposal.generator,
          .prompt = prompt,
          .raw_answer = c.code,
          .validation = c.diagnostics.has_errors() ? c.diagnostics.str() : std::string(),
          .outcome = c.valid() ? model::AttemptOutcome::valid : model::AttemptOutcome::invalid,
          .detail = notes};
}

void rank(std::vector<Candidate>& candidates, std::size_t max) {
  std::stable_sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    if (a.valid() != b.valid()) return a.valid();
    if (a.score != b.score) return a.score > b.score;
    return a.procedure.name < b.procedure.name;
  });
  std::vector<Candidate> kept;
  for (auto& c : candidates) {
    if (kept.size() == max) break;
    const bool repeat = std::ranges::any_of(
        kept, [&](const Candidate& k) { return k.procedure.operations == c.procedure.operations; });
    if (!repeat) kept.push_back(std::move(c));
  }
  candidates = std::move(kept);
}

}  // namespace mend::generate
