#pragma once
// One generation attempt: a generator's try at a procedure for a contingency (one LLM request, one repair
// round, one case-based adaptation), as plain data. The generators fill it; the repository stores every one
// (docs/repository.md), so the model is where both can see it.
#include <optional>
#include <string>
#include <string_view>

namespace mend::model {

// How an attempt ended.
enum class AttemptOutcome {
  valid,         // a procedure was read and validated without errors
  invalid,       // a procedure was read but validation found errors (see `validation`)
  unparsable,    // no procedure could be read from the answer
  truncated,     // the server stopped at its length limit (finish_reason "length")
  failed,        // no usable answer: a transport or HTTP error, a timeout, malformed JSON (see `detail`)
  no_candidate,  // the generator declined: nothing close enough to adapt (see `detail`)
};
[[nodiscard]] std::string_view to_string(AttemptOutcome);
[[nodiscard]] std::optional<AttemptOutcome> parse_attempt_outcome(std::string_view);

// Token counts as the server reports them in `usage`; empty when it reported none (never estimated here).
struct TokenCounts {
  std::optional<long long> prompt;
  std::optional<long long> completion;
  std::optional<long long> total;
  bool operator==(const TokenCounts&) const = default;
};

struct Attempt {
  std::string generator;  // the source word of what it makes: case-based, llm-code, llm-tree, llm-language
  std::string model;      // the model the server named; empty for offline generators
  std::string prompt;     // the whole request text as sent (never the API key)
  std::string raw_answer; // the answer as received
  TokenCounts tokens;
  std::optional<double> latency_s;  // request to answer, as measured by the generator
  std::string validation;           // the parser's or validator's messages, one per line; empty when valid
  int repair_round = 0;             // 0 = the first request, 1.. = repair rounds fed with `validation`
  AttemptOutcome outcome = AttemptOutcome::failed;
  std::string detail;               // what went wrong, or why no candidate, in one line
  bool operator==(const Attempt&) const = default;
};

}  // namespace mend::model
