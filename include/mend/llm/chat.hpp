#pragma once
// One client for OpenAI-compatible Chat Completions (POST {base}/chat/completions): OpenAI, llama.cpp's
// llama-server, Ollama, vLLM, LM Studio. Every call ends in a typed outcome, never an exception; transient
// failures (408, 409, 429, 5xx, a refused connection) are retried with exponential backoff that honours the
// server's retry-after; authentication, quota and context-length failures are not. An answer is read only up
// to answer_limit bytes, counted both as received and as decoded (gzip, br, zstd), so a huge, endless or
// compressed-bomb body costs at most that much memory. The answer text is data for the caller to parse: this
// module knows nothing about procedures. Nothing here logs the key, and every text a server reports is
// redacted of it before it leaves this module.
#include <mend/llm/config.hpp>

#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mend::llm {

// The most a reply body may hold, received or decoded: the limit of a procedure file (docs/robustness.md,
// "Limits"). A recovery procedure is a few kilobytes; a body past this is refused while it arrives.
inline constexpr std::size_t answer_limit = std::size_t{1} << 20;
// The most the header lines of one reply may hold together.
inline constexpr std::size_t header_limit = std::size_t{64} << 10;

struct Message {
  std::string role;  // "system" | "user" | "assistant"
  std::string content;
};

struct Request {
  std::vector<Message> messages;
  std::optional<double> temperature;
  std::optional<long long> seed;
  std::optional<long long> max_tokens;
  // Structured output, sent as the configured Constraint says (an empty one is never sent).
  std::string grammar;      // GBNF
  std::string json_schema;  // a JSON Schema document (text)
  std::string schema_name = "answer";  // [a-zA-Z0-9_-]{1,64}
};

enum class Outcome {
  ok,                 // an answer that finished normally (finish_reason "stop", or none given)
  truncated,          // finish_reason "length": the answer was cut off at the token limit
  refused,            // a refusal, or finish_reason "content_filter"
  malformed,          // HTTP 200 but not a Chat Completions answer (bad JSON, no choices, no content)
  too_large,          // the body or the headers passed their limit while arriving; reading stopped; not retried
  http_error,         // any other HTTP failure, with its status (after the retries it allows)
  unauthorized,       // 401 / 403: a wrong or missing key, or no access; not retried
  quota_exceeded,     // 429 insufficient_quota: retrying cannot help
  context_too_long,   // the prompt does not fit the model's context; not retried
  timeout,            // no complete answer within the request timeout; not retried
  connection_failed,  // no connection (refused, DNS, TLS), after the retries
};
[[nodiscard]] std::string_view to_string(Outcome);

struct Usage {  // as the server reports it; empty when it reports nothing
  std::optional<long long> prompt_tokens;
  std::optional<long long> completion_tokens;
  std::optional<long long> total_tokens;
};

struct Response {
  Outcome outcome = Outcome::connection_failed;
  std::string content;        // the answer text (also kept when truncated)
  std::string finish_reason;  // as the server sent it
  Usage usage;                // of the last attempt's answer
  int http_status = 0;        // of the last attempt; 0 when none arrived
  // What the server reported is quoted (Secret::quote): the key redacted, control characters escaped, bounded.
  std::string error_type;     // the server's error type/code, e.g. "insufficient_quota"
  std::string message;        // what went wrong, for people
  std::string model;          // the model the server says answered
  std::string system_fingerprint;
  std::string constraint;     // what was sent: "none", "json-schema", "grammar", "structured-outputs"
  int attempts = 0;
  std::chrono::milliseconds latency{0};  // from the first attempt to the outcome, waits included
  [[nodiscard]] bool ok() const { return outcome == Outcome::ok; }
  // "truncated (finish_reason length) after 1 attempt, 812 ms" and the like; never the key.
  [[nodiscard]] std::string summary() const;
};

// What one HTTP exchange gave (the transport's view, before any interpretation).
struct HttpReply {
  int status = 0;  // 0: no reply
  bool timed_out = false;
  bool too_large = false;       // reading stopped at answer_limit or header_limit (status is 0 then)
  std::string transport_error;  // when status is 0
  std::string body;
  std::vector<std::pair<std::string, std::string>> headers;  // names lower-cased
  [[nodiscard]] std::optional<std::string> header(std::string_view name) const;
};

// Whether to try again after a reply, and how long to wait first (retry-after-ms, retry-after in seconds,
// else initial_backoff * 2^retry capped at max_backoff, minus up to a quarter of jitter). `retry` counts
// from 0 for the first retry.
struct RetryDecision {
  bool retry = false;
  std::chrono::milliseconds wait{0};
};
[[nodiscard]] RetryDecision retry_decision(const HttpReply&, const Config&, int retry, double jitter01);

// Which constraint a request is sent with: the configured one (auto resolved by the server's address), or none
// when the request has no text for it.
[[nodiscard]] Constraint effective_constraint(const Request&, const Config&);

// The JSON body of a request, as the configured constraint asks (`constraint_sent` tells which was used).
[[nodiscard]] std::string request_body(const Request&, const Config&, std::string* constraint_sent = nullptr);
// Interprets a final reply (no retries left or none allowed).
[[nodiscard]] Response interpret(const HttpReply&, const Secret& key);

class Client {
 public:
  using Sleep = std::function<void(std::chrono::milliseconds)>;
  using Log = std::function<void(std::string_view line)>;
  explicit Client(Config config, Log log = {}, Sleep sleep = {});
  // One answer, after the retries the outcome allows.
  Response complete(const Request&) const;
  [[nodiscard]] const Config& config() const { return config_; }

 private:
  HttpReply post(const std::string& body) const;
  Config config_;
  Log log_;
  Sleep sleep_;
};

}  // namespace mend::llm
