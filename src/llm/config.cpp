#include <mend/llm/config.hpp>

#include <charconv>
#include <cstdlib>

namespace mend::llm {
namespace {

constexpr std::string_view default_openai_url = "https://api.openai.com/v1";

model::Error config_error(std::string message, std::string hint) {
  model::Error error{.message = message, .kind = model::ErrorKind::unreadable};
  error.details.error("llm-config", std::move(message), {}, {}, std::move(hint));
  return error;
}

// "scheme://" then the authority; returns the position where the path starts, or npos when it is no http(s) URL.
std::size_t path_start(std::string_view url) {
  std::size_t after_scheme = 0;
  if (url.starts_with("http://")) after_scheme = 7;
  else if (url.starts_with("https://")) after_scheme = 8;
  else return std::string_view::npos;
  const std::size_t slash = url.find('/', after_scheme);
  const std::size_t end = slash == std::string_view::npos ? url.size() : slash;
  if (end == after_scheme) return std::string_view::npos;  // no host
  return end;
}

std::string character_name(unsigned char c) {
  switch (c) {
    case '\r': return "a carriage return (CR)";
    case '\n': return "a line feed (LF)";
    case '\t': return "a tab";
    case ' ': return "a space";
    default: {
      static constexpr char hex[] = "0123456789abcdef";
      return std::string("the control character 0x") + hex[c >> 4] + hex[c & 0xf];
    }
  }
}

// An error when `value` (from `source`) holds a character that must never reach a request; it names where
// the character is, never the value itself (the key must not be printed).
std::optional<model::Error> unsafe_text(std::string_view source, std::string_view value, bool blanks,
                                        const std::string& hint) {
  const auto at = control_character(value, blanks);
  if (!at) return std::nullopt;
  return config_error(std::string(source) + " holds " + character_name(static_cast<unsigned char>(value[*at])) +
                          " at byte " + std::to_string(*at + 1) + "; it is not sent",
                      hint);
}

std::expected<std::string, model::Error> normalise_url(std::string url, std::string_view source) {
  if (auto bad = unsafe_text(source, url, false, "give the server's base URL, e.g. http://127.0.0.1:8080/v1"))
    return std::unexpected(std::move(*bad));
  while (url.ends_with('/')) url.pop_back();
  const std::size_t path = path_start(url);
  if (path == std::string::npos)
    return std::unexpected(config_error(std::string(source) + " is not an http:// or https:// URL: " +
                                            model::excerpt(url),
                                        "give the server's base URL, e.g. http://127.0.0.1:8080/v1"));
  if (path == url.size()) url += "/v1";  // a bare server address: the OpenAI routes live under /v1
  return url;
}

std::expected<long long, model::Error> number(const Environment& env, std::string_view name, long long fallback,
                                              long long min, long long max) {
  const auto text = env(name);
  if (!text || text->empty()) return fallback;
  long long value = 0;
  const auto [end, ec] = std::from_chars(text->data(), text->data() + text->size(), value);
  if (ec != std::errc{} || end != text->data() + text->size() || value < min || value > max)
    return std::unexpected(config_error(std::string(name) + " is not a whole number in " + std::to_string(min) +
                                            ".." + std::to_string(max) + ": " + model::excerpt(*text),
                                        "set it to a number in that range, or unset it"));
  return value;
}

}  // namespace

std::string Secret::redact(std::string text) const {
  if (value_.empty()) return text;
  for (std::size_t at = text.find(value_); at != std::string::npos; at = text.find(value_, at))
    text.replace(at, value_.size(), "[redacted]");
  return text;
}

std::string Secret::quote(std::string_view text, std::size_t max_bytes) const {
  return redact(model::excerpt(redact(std::string(text)), max_bytes));
}

std::optional<std::size_t> control_character(std::string_view text, bool blanks) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 || c == 0x7f || (!blanks && c == ' ')) return i;
  }
  return std::nullopt;
}

std::string_view to_string(Constraint c) {
  switch (c) {
    case Constraint::automatic: return "auto";
    case Constraint::none: return "none";
    case Constraint::json_schema: return "json-schema";
    case Constraint::grammar: return "grammar";
    case Constraint::structured_outputs: return "structured-outputs";
  }
  return "auto";
}

std::optional<Constraint> parse_constraint(std::string_view text) {
  for (Constraint c : {Constraint::automatic, Constraint::none, Constraint::json_schema, Constraint::grammar,
                       Constraint::structured_outputs})
    if (text == to_string(c)) return c;
  return std::nullopt;
}

std::string Config::endpoint() const { return base_url + "/chat/completions"; }

std::string Config::describe() const {
  // Credentials written into the URL (user:password@host) are not shown either.
  std::string shown = base_url;
  const std::size_t scheme_end = shown.find("://");
  const std::size_t at = shown.find('@');
  if (scheme_end != std::string::npos && at != std::string::npos && at < path_start(shown))
    shown.erase(scheme_end + 3, at - scheme_end - 2);
  return "model " + model + " at " + shown + (api_key.empty() ? " (no key)" : " (key set)");
}

Environment process_environment() {
  return [](std::string_view name) -> std::optional<std::string> {
    if (const char* value = std::getenv(std::string(name).c_str())) return std::string(value);
    return std::nullopt;
  };
}

std::expected<std::optional<Config>, model::Error> configure(const Overrides& overrides, const Environment& env) {
  const auto value = [&](std::string_view name) { return env(name).value_or(std::string{}); };
  Config config;
  const std::string key = value("OPENAI_API_KEY");
  if (auto bad = unsafe_text("OPENAI_API_KEY", key, false,
                             "set OPENAI_API_KEY to the key alone, without line breaks, tabs or spaces (a key file "
                             "saved with Windows line ends holds a CR: strip it with tr -d '\\r\\n')"))
    return std::unexpected(std::move(*bad));
  config.api_key = Secret(key);
  std::string url = overrides.url;
  std::string_view url_source = "--llm-url";
  if (url.empty()) {
    url = value("OPENAI_BASE_URL");
    url_source = "OPENAI_BASE_URL";
  }
  if (url.empty()) {
    if (config.api_key.empty()) return std::nullopt;
    url = default_openai_url;
  }
  auto base = normalise_url(std::move(url), url_source);
  if (!base) return std::unexpected(base.error());
  config.base_url = std::move(*base);

  config.model = overrides.model.empty() ? value("MEND_LLM_MODEL") : overrides.model;
  if (auto bad = unsafe_text(overrides.model.empty() ? "MEND_LLM_MODEL" : "--llm-model", config.model, true,
                             "give the model's name as the server lists it, on one line, e.g. gpt-4o-mini"))
    return std::unexpected(std::move(*bad));
  if (config.model.empty())
    return std::unexpected(config_error("an LLM is configured (" + config.base_url + ") but no model is named",
                                        "set MEND_LLM_MODEL or pass --llm-model, e.g. gpt-4o-mini"));

  if (const std::string text = value("MEND_LLM_CONSTRAINT"); !text.empty()) {
    const auto constraint = parse_constraint(text);
    if (!constraint)
      return std::unexpected(config_error("MEND_LLM_CONSTRAINT is not one of auto, none, json-schema, grammar, "
                                          "structured-outputs: " + model::excerpt(text),
                                          "set one of those names, or unset it for auto"));
    config.constraint = *constraint;
  }
  const auto timeout = number(env, "MEND_LLM_TIMEOUT", 600, 1, 86400);
  if (!timeout) return std::unexpected(timeout.error());
  config.request_timeout = std::chrono::seconds(*timeout);
  const auto retries = number(env, "MEND_LLM_RETRIES", config.max_retries, 0, 10);
  if (!retries) return std::unexpected(retries.error());
  config.max_retries = static_cast<int>(*retries);
  return config;
}

std::string not_configured_message(std::string_view offline) {
  return "no LLM configured (set OPENAI_BASE_URL or OPENAI_API_KEY, and MEND_LLM_MODEL): using " + std::string(offline);
}

}  // namespace mend::llm
