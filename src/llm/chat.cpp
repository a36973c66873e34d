#include <mend/llm/chat.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <random>
#include <thread>

namespace mend::llm {
namespace {

using nlohmann::json;

bool is_openai(const Config& config) {
  return config.base_url.starts_with("https://api.openai.com/") || config.base_url == "https://api.openai.com";
}

std::string string_field(const json& object, std::string_view key) {
  if (!object.is_object()) return {};
  const auto it = object.find(key);
  if (it == object.end()) return {};
  if (it->is_string()) return it->get<std::string>();
  if (it->is_number_integer()) return std::to_string(it->get<long long>());
  return {};
}

std::optional<long long> count_field(const json& object, std::string_view key) {
  const auto it = object.find(key);
  if (it == object.end() || !it->is_number_integer()) return std::nullopt;
  return it->get<long long>();
}

// The error a server described, in any of the shapes the five servers use: {"error":{"message","type","code"}}
// (OpenAI, llama-server, newer vLLM), {"error":"text"} (Ollama), {"object":"error","message","type"} (older vLLM).
struct ServerError {
  std::string type;
  std::string code;
  std::string message;
};

std::optional<ServerError> server_error(const json& body) {
  if (!body.is_object()) return std::nullopt;
  if (const auto it = body.find("error"); it != body.end()) {
    if (it->is_string()) return ServerError{.message = it->get<std::string>()};
    if (it->is_object())
      return ServerError{.type = string_field(*it, "type"), .code = string_field(*it, "code"),
                         .message = string_field(*it, "message")};
  }
  if (string_field(body, "object") == "error")
    return ServerError{.type = string_field(body, "type"), .code = string_field(body, "code"),
                       .message = string_field(body, "message")};
  return std::nullopt;
}

std::string lower(std::string text) {
  std::ranges::transform(text, text.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

bool is_quota(const ServerError& e) { return e.type == "insufficient_quota" || e.code == "insufficient_quota"; }

bool is_context_length(const ServerError& e) {
  const std::string message = lower(e.message);
  return e.code == "context_length_exceeded" || e.type == "exceed_context_size_error" ||
         message.find("context length") != std::string::npos ||
         message.find("context window") != std::string::npos ||
         message.find("maximum context") != std::string::npos;
}

std::optional<ServerError> parsed_error(const HttpReply& reply) {
  const json body = json::parse(reply.body, nullptr, false);
  return body.is_discarded() ? std::nullopt : server_error(body);
}

std::optional<double> number_header(const HttpReply& reply, std::string_view name) {
  const auto text = reply.header(name);
  if (!text) return std::nullopt;
  double value = 0;
  const auto [end, ec] = std::from_chars(text->data(), text->data() + text->size(), value);
  if (ec != std::errc{} || end != text->data() + text->size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

}  // namespace

std::string_view to_string(Outcome outcome) {
  switch (outcome) {
    case Outcome::ok: return "ok";
    case Outcome::truncated: return "truncated";
    case Outcome::refused: return "refused";
    case Outcome::malformed: return "malformed";
    case Outcome::too_large: return "too-large";
    case Outcome::http_error: return "http-error";
    case Outcome::unauthorized: return "unauthorized";
    case Outcome::quota_exceeded: return "quota-exceeded";
    case Outcome::context_too_long: return "context-too-long";
    case Outcome::timeout: return "timeout";
    case Outcome::connection_failed: return "connection-failed";
  }
  return "unknown";
}

Constraint effective_constraint(const Request& request, const Config& config) {
  Constraint c = config.constraint;
  if (c == Constraint::automatic) {
    if (is_openai(config)) c = Constraint::json_schema;  // OpenAI refuses unknown fields such as "grammar"
    else c = request.grammar.empty() ? Constraint::json_schema : Constraint::grammar;
  }
  const bool has = c == Constraint::json_schema ? !request.json_schema.empty()
                   : c == Constraint::none      ? true
                                                : !request.grammar.empty();
  return has ? c : Constraint::none;
}

std::string Response::summary() const {
  std::string text(to_string(outcome));
  if (http_status != 0 && outcome != Outcome::ok) text += " (HTTP " + std::to_string(http_status) + ")";
  if (!finish_reason.empty() && outcome != Outcome::ok) text += " (finish_reason " + finish_reason + ")";
  if (!message.empty()) text += ": " + message;
  text += " after " + std::to_string(attempts) + (attempts == 1 ? " attempt, " : " attempts, ") +
          std::to_string(latency.count()) + " ms";
  return text;
}

std::optional<std::string> HttpReply::header(std::string_view name) const {
  for (const auto& [key, value] : headers)
    if (key == name) return value;
  return std::nullopt;
}

RetryDecision retry_decision(const HttpReply& reply, const Config& config, int retry, double jitter01) {
  if (retry >= config.max_retries) return {};
  bool retry_it = false;
  if (reply.status == 0) {
    // A timeout already spent the caller's whole budget for this attempt; a server that sent too much once
    // will do it again.
    retry_it = !reply.timed_out && !reply.too_large;
  } else if (const auto should = reply.header("x-should-retry"); should && (*should == "true" || *should == "false")) {
    retry_it = *should == "true";
  } else if (reply.status == 408 || reply.status == 409 || reply.status == 429 || reply.status >= 500) {
    const auto error = parsed_error(reply);
    retry_it = !(error && (is_quota(*error) || is_context_length(*error)));
  }
  if (!retry_it) return {};
  // The server's own wait first (within a minute), else exponential backoff with jitter.
  if (const auto ms = number_header(reply, "retry-after-ms"); ms && *ms >= 0 && *ms <= 60000)
    return {true, std::chrono::milliseconds(static_cast<long long>(std::ceil(*ms)))};
  if (const auto s = number_header(reply, "retry-after"); s && *s >= 0 && *s <= 60)
    return {true, std::chrono::milliseconds(static_cast<long long>(std::ceil(*s * 1000)))};
  const double base = std::min<double>(static_cast<double>(config.max_backoff.count()),
                                       static_cast<double>(config.initial_backoff.count()) * std::pow(2.0, retry));
  const double factor = 1.0 - 0.25 * std::clamp(jitter01, 0.0, 1.0);
  return {true, std::chrono::milliseconds(static_cast<long long>(base * factor))};
}

std::string request_body(const Request& request, const Config& config, std::string* constraint_sent) {
  json body = {{"model", config.model}, {"messages", json::array()}, {"stream", false}};
  for (const Message& m : request.messages) body["messages"].push_back({{"role", m.role}, {"content", m.content}});
  if (request.temperature) body["temperature"] = *request.temperature;
  if (request.seed) body["seed"] = *request.seed;
  if (request.max_tokens) body[is_openai(config) ? "max_completion_tokens" : "max_tokens"] = *request.max_tokens;
  const Constraint constraint = effective_constraint(request, config);
  switch (constraint) {
    case Constraint::json_schema: {
      json schema = json::parse(request.json_schema, nullptr, false);
      if (schema.is_discarded()) schema = json::object();  // the caller's bug; the answer is validated anyway
      body["response_format"] = {{"type", "json_schema"},
                                 {"json_schema", {{"name", request.schema_name}, {"schema", std::move(schema)}}}};
      break;
    }
    case Constraint::grammar:
      body["grammar"] = request.grammar;
      body["cache_prompt"] = false;  // llama-server: reused prompt caches make seeded sampling non-repeatable
      break;
    case Constraint::structured_outputs:
      body["structured_outputs"] = {{"grammar", request.grammar}};
      break;
    case Constraint::none:
    case Constraint::automatic:
      break;
  }
  if (constraint_sent) *constraint_sent = std::string(to_string(constraint));
  // Text that is not UTF-8 (a cell's or an instruction's bytes) is sent with U+FFFD rather than thrown on.
  return body.dump(-1, ' ', false, json::error_handler_t::replace);
}

Response interpret(const HttpReply& reply, const Secret& key) {
  const auto quoted = [&](std::string_view text, std::size_t max_bytes) { return key.quote(text, max_bytes); };
  Response response;
  response.http_status = reply.status;
  if (reply.too_large) {
    response.outcome = Outcome::too_large;
    response.message = quoted(reply.transport_error, 300) +
                       "; reading stopped there. A recovery procedure takes a few kilobytes: check that the "
                       "server (OPENAI_BASE_URL or --llm-url) is a Chat Completions server that honours max_tokens";
    return response;
  }
  if (reply.status == 0) {
    response.outcome = reply.timed_out ? Outcome::timeout : Outcome::connection_failed;
    response.message = quoted(reply.transport_error, 300);
    return response;
  }
  const json body = json::parse(reply.body, nullptr, false);
  const auto error = body.is_discarded() ? std::nullopt : server_error(body);
  if (reply.status != 200 || error) {
    response.outcome = reply.status == 401 || reply.status == 403 ? Outcome::unauthorized
                       : error && is_quota(*error)                ? Outcome::quota_exceeded
                       : error && is_context_length(*error)       ? Outcome::context_too_long
                                                                  : Outcome::http_error;
    if (error) {
      response.error_type = quoted(!error->code.empty() && error->type.empty() ? error->code : error->type, 100);
      response.message = quoted(error->message, 300);
    } else {
      response.message = "HTTP " + std::to_string(reply.status) + ": " + quoted(reply.body, 200);
    }
    return response;
  }
  response.outcome = Outcome::malformed;
  if (body.is_discarded() || !body.is_object()) {
    response.message = "the answer is not a JSON object: " + quoted(reply.body, 200);
    return response;
  }
  response.model = quoted(string_field(body, "model"), 200);
  response.system_fingerprint = quoted(string_field(body, "system_fingerprint"), 200);
  if (const auto usage = body.find("usage"); usage != body.end() && usage->is_object())
    response.usage = {count_field(*usage, "prompt_tokens"), count_field(*usage, "completion_tokens"),
                      count_field(*usage, "total_tokens")};
  const auto choices = body.find("choices");
  if (choices == body.end() || !choices->is_array() || choices->empty() || !(*choices)[0].is_object()) {
    response.message = "the answer has no choices";
    return response;
  }
  const json& choice = (*choices)[0];
  response.finish_reason = quoted(string_field(choice, "finish_reason"), 100);
  const auto message = choice.find("message");
  if (message == choice.end() || !message->is_object()) {
    response.message = "the first choice has no message";
    return response;
  }
  if (const std::string refusal = string_field(*message, "refusal"); !refusal.empty()) {
    response.outcome = Outcome::refused;
    response.message = quoted(refusal, 300);
    return response;
  }
  const auto content = message->find("content");
  const bool has_content = content != message->end() && content->is_string();
  if (has_content) response.content = key.redact(content->get<std::string>());
  if (response.finish_reason == "content_filter") {
    response.outcome = Outcome::refused;
    response.message = "the server's content filter stopped the answer";
  } else if (response.finish_reason == "length") {
    response.outcome = Outcome::truncated;
    response.message = "the answer was cut off at the token limit";
  } else if (!has_content) {
    response.message = "the message has no text content";
  } else {
    response.outcome = Outcome::ok;
  }
  return response;
}

Client::Client(Config config, Log log, Sleep sleep)
    : config_(std::move(config)), log_(std::move(log)), sleep_(std::move(sleep)) {
  if (!sleep_) sleep_ = [](std::chrono::milliseconds wait) { std::this_thread::sleep_for(wait); };
}

Response Client::complete(const Request& request) const {
  if (const auto at = control_character(config_.api_key.reveal(), false)) {
    Response refused;  // configure() refuses such a key; a Config built otherwise must not inject headers either
    refused.message = "the API key holds a control character or a space at byte " + std::to_string(*at + 1) +
                      ": no request was sent (set OPENAI_API_KEY to the key alone)";
    return refused;
  }
  std::string constraint;
  const std::string body = request_body(request, config_, &constraint);
  thread_local std::mt19937 jitter_source{std::random_device{}()};
  std::uniform_real_distribution<double> jitter(0.0, 1.0);
  const auto start = std::chrono::steady_clock::now();
  for (int attempt = 0;; ++attempt) {
    const HttpReply reply = post(body);
    const RetryDecision next = retry_decision(reply, config_, attempt, jitter(jitter_source));
    if (!next.retry) {
      Response response = interpret(reply, config_.api_key);
      response.attempts = attempt + 1;
      response.constraint = constraint;
      response.latency = std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - start);
      return response;
    }
    if (log_) {
      const std::string what = reply.status == 0 ? "no connection (" + config_.api_key.quote(reply.transport_error, 300) + ")"
                                                 : "HTTP " + std::to_string(reply.status);
      log_("llm: " + what + ", retrying in " + std::to_string(next.wait.count()) + " ms (retry " +
           std::to_string(attempt + 1) + " of " + std::to_string(config_.max_retries) + ")");
    }
    sleep_(next.wait);
  }
}

}  // namespace mend::llm
