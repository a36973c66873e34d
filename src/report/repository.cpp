#include <mend/report/repository.hpp>

namespace mend::report {

Json contingency(const model::Contingency& c) {
  Json out = Json::object();
  auto put = [&](const char* key, const std::string& value) {
    if (!value.empty()) out[key] = value;
  };
  put("name", c.name);
  if (c.category) out["category"] = std::string(model::to_string(*c.category));
  put("failed", c.failed);
  put("agent", c.agent);
  put("part", c.part);
  put("description", c.description);
  return out;
}

Json entry(const repository::Entry& e) {
  Json out;
  out["id"] = e.id;
  out["cell"] = e.cell;
  out["name"] = e.procedure.name;
  out["status"] = std::string(repository::to_string(e.status));
  out["source"] = std::string(repository::to_string(e.source));
  out["contingency"] = contingency(e.procedure.contingency);
  out["signals"] = {{"agent_kind", e.signals.agent_kind}, {"station", e.signals.station}};
  out["created"] = e.created;
  if (e.review)
    out["review"] = {{"reviewer", e.review->reviewer}, {"reason", e.review->reason}, {"time", e.review->time},
                     {"simulated", e.review->simulated}};
  if (e.edits) out["edits"] = *e.edits;
  if (e.superseded_by) out["superseded_by"] = *e.superseded_by;
  out["operations"] = e.procedure.operations.size();
  out["code"] = e.code;
  return out;
}

Json attempt(const model::Attempt& t, bool texts) {
  auto optional = [](const auto& value) { return value ? Json(*value) : Json(nullptr); };
  Json out;
  out["generator"] = t.generator;
  out["model"] = t.model;
  out["repair_round"] = t.repair_round;
  out["outcome"] = std::string(model::to_string(t.outcome));
  out["detail"] = t.detail;
  out["validation"] = t.validation;
  out["tokens"] = {{"prompt", optional(t.tokens.prompt)},
                   {"completion", optional(t.tokens.completion)},
                   {"total", optional(t.tokens.total)}};
  out["latency_s"] = optional(t.latency_s);
  out["prompt_characters"] = t.prompt.size();
  if (texts) {
    out["prompt"] = t.prompt;
    out["raw_answer"] = t.raw_answer;
  }
  return out;
}

Json attempt(const repository::StoredAttempt& a, bool texts) {
  Json out = attempt(a.attempt, texts);
  out["id"] = a.id;
  out["time"] = a.time;
  return out;
}

Json match(std::size_t rank, const repository::Match& m) {
  Json out;
  out["rank"] = rank;
  out["score"] = m.score;
  out["text"] = m.text;
  out["shared_words"] = m.shared_words;
  out["same_category"] = m.same_category;
  out["same_agent_kind"] = m.same_agent_kind;
  out["same_station"] = m.same_station;
  out["same_cell"] = m.same_cell;
  out["entry"] = entry(m.entry);
  return out;
}

}  // namespace mend::report
