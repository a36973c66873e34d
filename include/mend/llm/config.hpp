#pragma once
// Where mend's LLM is and how to talk to it (docs/llm.md). Read the way the OpenAI ecosystem expects:
// OPENAI_BASE_URL, OPENAI_API_KEY and MEND_LLM_MODEL from the environment, each overridable by a command-line
// option. The key is held in a Secret, which has no printing or streaming operation: it reaches only the
// Authorization header of a request.
#include <mend/model/diagnostic.hpp>

#include <chrono>
#include <expected>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace mend::llm {

class Secret {
 public:
  Secret() = default;
  explicit Secret(std::string value) : value_(std::move(value)) {}
  [[nodiscard]] bool empty() const { return value_.empty(); }
  // For the Authorization header only.
  [[nodiscard]] const std::string& reveal() const { return value_; }
  // `text` with every occurrence of the secret replaced by "[redacted]" (servers quote a wrong key back).
  [[nodiscard]] std::string redact(std::string text) const;
  // Text a server reported, fit to store, log or print: the secret replaced, control characters and broken
  // UTF-8 escaped (model::excerpt), at most about `max_bytes`. Redacted before and after the cut, so neither
  // a key split by a control character nor one cut in half survives.
  [[nodiscard]] std::string quote(std::string_view text, std::size_t max_bytes) const;

 private:
  std::string value_;
};

// How the answer is constrained, as the server understands it (docs/llm.md, "Structured output").
enum class Constraint {
  automatic,           // json-schema on api.openai.com, grammar elsewhere (llama-server's field)
  none,                // plain text; the answer is still parsed and validated
  json_schema,         // response_format {"type":"json_schema"} (OpenAI, llama-server, Ollama, vLLM, LM Studio)
  grammar,             // "grammar": GBNF (llama-server)
  structured_outputs,  // "structured_outputs": {"grammar": GBNF} (vLLM)
};
[[nodiscard]] std::string_view to_string(Constraint);
[[nodiscard]] std::optional<Constraint> parse_constraint(std::string_view);

struct Config {
  std::string base_url;  // up to and including /v1, e.g. "http://127.0.0.1:8080/v1"
  std::string model;
  Secret api_key;        // empty: no Authorization header (local servers)
  Constraint constraint = Constraint::automatic;
  std::chrono::milliseconds connect_timeout{5000};
  std::chrono::milliseconds request_timeout{600000};  // one attempt, from connect to the last byte
  int max_retries = 2;                                // attempts after the first one
  std::chrono::milliseconds initial_backoff{500};     // doubled per retry, capped at max_backoff
  std::chrono::milliseconds max_backoff{8000};
  [[nodiscard]] std::string endpoint() const;         // base_url + "/chat/completions"
  // "model gpt-4o-mini at https://api.openai.com/v1 (key set)": what mend says it uses; never the key.
  [[nodiscard]] std::string describe() const;
};

// Command-line values that win over the environment (empty = not given).
struct Overrides {
  std::string url;
  std::string model;
};

using Environment = std::function<std::optional<std::string>(std::string_view name)>;
// The position of the first byte of `text` below 0x20 or 0x7f (DEL), and of the first space when `blanks` is
// false; nullopt when there is none. Such text cannot go into an HTTP header: CR and LF would end it.
[[nodiscard]] std::optional<std::size_t> control_character(std::string_view text, bool blanks = true);

// The process environment (getenv).
[[nodiscard]] Environment process_environment();

// The configuration from the environment and the overrides. No URL and no key: nullopt (no LLM is
// configured; callers fall back to the case-based generator and say so). A key alone means OpenAI's URL.
// Errors (a URL that is not http(s), no model, a bad MEND_LLM_* number, a key, model or URL holding a control
// character) name the variable or option and the fix; the key itself is never quoted.
// Further variables: MEND_LLM_CONSTRAINT, MEND_LLM_TIMEOUT (seconds per attempt), MEND_LLM_RETRIES.
std::expected<std::optional<Config>, model::Error> configure(const Overrides& = {},
                                                             const Environment& = process_environment());

// The one line mend prints when no LLM is configured and `offline` (what answers instead, e.g. "the
// case-based generator") is used.
[[nodiscard]] std::string not_configured_message(std::string_view offline = "the case-based generator");

}  // namespace mend::llm
