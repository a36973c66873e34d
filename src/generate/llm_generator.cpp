#include <mend/generate/llm_generator.hpp>
#include <mend/procedure/extract.hpp>

#include <algorithm>

namespace mend::generate {
namespace {

// The most of one answer, and of the problems found in it, that an attempt keeps and a repair prompt quotes
// back. A recovery procedure is a few kilobytes; an answer may hold up to llm::answer_limit, which must not be
// stored, and sent again, whole in every round.
constexpr std::size_t kept_answer_bytes = std::size_t{64} << 10;
constexpr std::size_t kept_problem_bytes = std::size_t{16} << 10;

// `text` cut to at most `max_bytes` at a UTF-8 character boundary.
std::string_view cut(std::string_view text, std::size_t max_bytes) {
  if (text.size() <= max_bytes) return text;
  std::size_t end = max_bytes;
  while (end > 0 && (static_cast<unsigned char>(text[end]) & 0xc0) == 0x80) --end;
  return text.substr(0, end);
}

// The problems, with a last line saying how much was left out.
std::string kept_problems(const std::string& problems) {
  const std::string_view kept = cut(problems, kept_problem_bytes);
  if (kept.size() == problems.size()) return problems;
  return std::string(kept) + "\n... (" + std::to_string(problems.size() - kept.size()) + " more bytes of problems)\n";
}

void add_detail(model::Attempt& a, std::string_view text) {
  a.detail += (a.detail.empty() ? "" : "; ") + std::string(text);
}

// A later round's procedure is trusted a little less: the model needed to be told what was wrong.
double score_of(int round) { return std::max(0.5, 0.9 - 0.1 * round); }

model::TokenCounts tokens_of(const llm::Usage& u) {
  return {.prompt = u.prompt_tokens, .completion = u.completion_tokens, .total = u.total_tokens};
}

std::string conversation_text(const std::vector<llm::Message>& messages) {
  Prompt p;
  p.messages = messages;
  return p.text();
}

// What the extractor left out of an answer, one line each, for the repair message and the attempt.
std::string skipped_lines(const procedure::Extraction& x) {
  std::string out;
  for (const auto& s : x.skipped) {
    if (s.reason == "prose") continue;  // prose around the code is normal and harmless
    out += "lines " + std::to_string(s.first_line) + "-" + std::to_string(s.last_line) + ": " + s.reason + "\n";
  }
  return out;
}

// The outcome of one answer: the valid candidates in it, or the problems to send back.
struct Reading {
  std::vector<Candidate> valid;
  model::AttemptOutcome outcome = model::AttemptOutcome::unparsable;
  std::string problems;
  std::vector<std::string> notes;
};

Reading read_answer(const std::string& answer, const Request& request, const Prompt& prompt, int round,
                    std::string_view generator) {
  Reading r;
  const procedure::Extraction x = procedure::extract(answer, "answer", request.contingency);
  r.notes = x.notes;
  if (x.procedures.empty()) {
    r.problems = skipped_lines(x) + "no procedure was found: write one `def " + prompt.function_name +
                 "():` with toolset calls";
    return r;
  }
  r.outcome = model::AttemptOutcome::invalid;
  std::string errors;
  for (procedure::Procedure p : x.procedures) {
    if (p.contingency.empty()) p.contingency = request.contingency;
    std::vector<std::string> notes = x.notes;
    notes.push_back(std::string(generator) + (round == 0 ? ", first answer" : ", repair round " + std::to_string(round)));
    Candidate c = make_candidate(std::move(p), request, score_of(round), std::move(notes));
    if (c.valid()) {
      r.valid.push_back(std::move(c));
    } else {
      for (const auto& d : c.diagnostics.items)
        if (d.severity == model::Severity::error) errors += "procedure `" + c.procedure.name + "`: " + d.str() + "\n";
    }
  }
  if (!r.valid.empty()) {
    r.outcome = model::AttemptOutcome::valid;
    return r;
  }
  r.problems = skipped_lines(x) + errors;
  return r;
}

}  // namespace

LlmGenerator::LlmGenerator(LlmFormat format, const llm::Client& client, LlmOptions options, const Generator* fallback)
    : format_(format), client_(client), options_(options), fallback_(fallback) {}

std::expected<Proposal, model::Error> LlmGenerator::generate(const Request& request) const {
  if (auto checked = check_request(request); !checked) return std::unexpected(checked.error());
  if (format_ == LlmFormat::language && request.instruction.empty()) {
    model::Error e;
    e.kind = model::ErrorKind::invalid;
    e.message = "no instruction given: the language-to-code generator turns an expert's instruction into a procedure";
    return std::unexpected(std::move(e));
  }
  Prompt prompt = build_prompt(request, format_, {.max_htn_lines = options_.max_htn_lines});
  llm::Request chat{.messages = prompt.messages,
                    .temperature = options_.temperature,
                    .seed = options_.seed,
                    .max_tokens = options_.max_tokens,
                    .grammar = prompt.grammar,
                    .json_schema = prompt.json_schema,
                    .schema_name = "procedure"};
  // Held to the ops schema, the model can only write ops JSON, so the prompt asks for that instead of code. The
  // tree's schema is the tree's own: its prompt stays as it is.
  const bool ops_answer = format_ != LlmFormat::tree &&
                          llm::effective_constraint(chat, client_.config()) == llm::Constraint::json_schema;
  if (ops_answer) {
    prompt = build_prompt(request, format_, {.ops_answer = true, .max_htn_lines = options_.max_htn_lines});
    chat.messages = prompt.messages;
  }
  Proposal out;
  out.source = source();
  out.generator = std::string(name());
  out.notes.push_back("prompt " + std::to_string(prompt.characters()) + " characters, " +
                      std::to_string(request.examples.size()) + " example(s), to " + client_.config().describe());
  std::vector<Candidate> found;
  std::string stop_reason;
  for (int round = 0; round <= options_.repair_rounds; ++round) {
    const llm::Response response = client_.complete(chat);
    const std::string_view answer = cut(response.content, kept_answer_bytes);
    model::Attempt a{.generator = out.generator,
                     .model = response.model.empty() ? client_.config().model : response.model,
                     .prompt = conversation_text(chat.messages),
                     .raw_answer = std::string(answer),
                     .tokens = tokens_of(response.usage),
                     .latency_s = std::chrono::duration<double>(response.latency).count(),
                     .repair_round = round};
    if (answer.size() < response.content.size())
      add_detail(a, "the answer holds " + std::to_string(response.content.size()) + " bytes: only its first " +
                        std::to_string(answer.size()) + " are kept here, and quoted in a repair request");
    if (round == 0 && response.usage.prompt_tokens)
      out.notes.push_back("the server counted " + std::to_string(*response.usage.prompt_tokens) + " prompt tokens");
    std::string problems;
    if (response.outcome == llm::Outcome::truncated) {
      a.outcome = model::AttemptOutcome::truncated;
      problems = "the answer was cut off at the token limit (finish_reason length): write a shorter procedure";
      add_detail(a, response.summary());
    } else if (!response.ok()) {
      a.outcome = model::AttemptOutcome::failed;
      add_detail(a, response.summary());
      stop_reason = "the LLM request failed: " + response.summary();
      out.attempts.push_back(std::move(a));
      break;  // the client already retried what can be retried
    } else {
      Reading reading = read_answer(response.content, request, prompt, round, out.generator);
      a.outcome = reading.outcome;
      problems = reading.problems;
      for (const auto& n : reading.notes) add_detail(a, n);
      if (!reading.valid.empty()) {
        out.valid_at_round = round;
        for (auto& c : reading.valid) {
          c.attempt = out.attempts.size();
          found.push_back(std::move(c));
        }
        out.attempts.push_back(std::move(a));
        break;
      }
    }
    problems = kept_problems(problems);
    a.validation = problems;
    out.attempts.push_back(std::move(a));
    stop_reason = "no valid procedure after " + std::to_string(round + 1) + " request(s); the last answer: " +
                  problems.substr(0, problems.find('\n'));
    if (round < options_.repair_rounds) {
      chat.messages.push_back({"assistant", std::string(answer)});
      chat.messages.push_back({"user", repair_message(problems, prompt, format_, ops_answer)});
    }
  }
  if (!found.empty()) {
    rank(found, request.max_candidates);
    out.candidates = std::move(found);
    return out;
  }
  if (!fallback_) {
    out.no_confident_reason = stop_reason;
    return out;
  }
  auto fallback = fallback_->generate(request);
  if (!fallback) return std::unexpected(fallback.error());
  fallback->notes.insert(fallback->notes.begin(), out.notes.begin(), out.notes.end());
  fallback->notes.push_back(out.generator + " gave no procedure (" + stop_reason + "); the " +
                            std::string(fallback_->name()) + " generator answered instead");
  fallback->attempts.insert(fallback->attempts.begin(), out.attempts.begin(), out.attempts.end());
  for (auto& c : fallback->candidates)
    if (c.attempt) *c.attempt += out.attempts.size();
  return fallback;
}

}  // namespace mend::generate
