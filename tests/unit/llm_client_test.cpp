// The Chat Completions client against the loopback test server: every scripted exchange ends in its typed
// outcome, retries follow the server's retry-after, and the key never appears in anything the client says.
#include "chat_server.hpp"
#include "llm_loopback.hpp"

#include <mend/llm/chat.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <map>

namespace mend::llm {
namespace {

using namespace std::chrono_literals;
using nlohmann::json;

constexpr std::string_view test_key = "sk-test-3f9a1c77e2b14d0c9e5a";

Config loopback(const test::ChatServer& server) { return test::loopback_config(server, test_key); }

// A client whose waits are recorded instead of slept, and whose log lines are kept.
struct Recorder {
  std::vector<std::chrono::milliseconds> waits;
  std::vector<std::string> log;
  Client client(Config config) {
    return Client(std::move(config), [this](std::string_view line) { log.emplace_back(line); },
                  [this](std::chrono::milliseconds wait) { waits.push_back(wait); });
  }
};

Request ask(std::string text = "Write the procedure.") {
  return Request{.messages = {{"system", "You write contingency handling procedures."}, {"user", std::move(text)}},
                 .temperature = 0.0,
                 .seed = 7,
                 .max_tokens = 512};
}

TEST(LlmClient, CleanAnswerIsOkWithUsageModelAndFinishReason) {
  test::ChatServer server;
  server.answer("def recovery_x():\n    toolset.add_node(planning_node, \"a\", \"sequential\")\n");
  Recorder rec;
  const Response r = rec.client(loopback(server)).complete(ask("one two three"));
  ASSERT_EQ(r.outcome, Outcome::ok) << r.summary();
  EXPECT_EQ(r.content, "def recovery_x():\n    toolset.add_node(planning_node, \"a\", \"sequential\")\n");
  EXPECT_EQ(r.finish_reason, "stop");
  EXPECT_EQ(r.http_status, 200);
  EXPECT_EQ(r.attempts, 1);
  EXPECT_EQ(r.model, "test-model");
  EXPECT_EQ(r.system_fingerprint, "fp_mend_test");
  // The server counts words: 5 in the system message, 3 in the user's, 5 in the answer.
  EXPECT_EQ(r.usage.prompt_tokens, 8);
  EXPECT_EQ(r.usage.completion_tokens, 5);
  EXPECT_EQ(r.usage.total_tokens, 13);
  EXPECT_TRUE(rec.waits.empty());
}

TEST(LlmClient, RequestCarriesModelMessagesSeedTemperatureAndBearerKey) {
  test::ChatServer server;
  server.answer("ok");
  Recorder rec;
  ASSERT_TRUE(rec.client(loopback(server)).complete(ask("hello")).ok());
  const auto requests = server.requests();
  ASSERT_EQ(requests.size(), 1u);
  EXPECT_EQ(requests[0].authorization, "Bearer " + std::string(test_key));
  const json body = json::parse(requests[0].body);
  EXPECT_EQ(body["model"], "test-model");
  EXPECT_EQ(body["seed"], 7);
  EXPECT_EQ(body["temperature"], 0.0);
  EXPECT_EQ(body["max_tokens"], 512);
  EXPECT_EQ(body["stream"], false);
  ASSERT_EQ(body["messages"].size(), 2u);
  EXPECT_EQ(body["messages"][1]["role"], "user");
  EXPECT_EQ(body["messages"][1]["content"], "hello");
  EXPECT_FALSE(body.contains("grammar"));
  EXPECT_FALSE(body.contains("response_format"));
}

TEST(LlmClient, NoKeyMeansNoAuthorizationHeader) {
  test::ChatServer server;
  server.answer("ok");
  Config config = loopback(server);
  config.api_key = Secret();
  Recorder rec;
  ASSERT_TRUE(rec.client(config).complete(ask()).ok());
  EXPECT_EQ(server.requests().at(0).authorization, "");
}

TEST(LlmClient, ConstraintFieldsFollowTheConfiguredServerKind) {
  Request request = ask();
  request.grammar = "root ::= \"x\"";
  request.json_schema = R"({"type":"object"})";
  request.schema_name = "procedure";
  Config config;
  config.base_url = "http://127.0.0.1:8080/v1";
  config.model = "m";
  std::string sent;
  // auto on a local server: llama-server's grammar field, with the prompt cache off for repeatable sampling
  json body = json::parse(request_body(request, config, &sent));
  EXPECT_EQ(sent, "grammar");
  EXPECT_EQ(body["grammar"], "root ::= \"x\"");
  EXPECT_EQ(body["cache_prompt"], false);
  EXPECT_FALSE(body.contains("response_format"));
  // auto on OpenAI: the JSON schema, and max_completion_tokens
  config.base_url = "https://api.openai.com/v1";
  body = json::parse(request_body(request, config, &sent));
  EXPECT_EQ(sent, "json-schema");
  EXPECT_EQ(body["response_format"]["type"], "json_schema");
  EXPECT_EQ(body["response_format"]["json_schema"]["name"], "procedure");
  EXPECT_EQ(body["response_format"]["json_schema"]["schema"]["type"], "object");
  EXPECT_FALSE(body.contains("grammar"));
  EXPECT_EQ(body["max_completion_tokens"], 512);
  // vLLM's structured_outputs
  config.constraint = Constraint::structured_outputs;
  body = json::parse(request_body(request, config, &sent));
  EXPECT_EQ(sent, "structured-outputs");
  EXPECT_EQ(body["structured_outputs"]["grammar"], "root ::= \"x\"");
  // none, and a constraint the request has no text for, send nothing
  config.constraint = Constraint::none;
  body = json::parse(request_body(request, config, &sent));
  EXPECT_EQ(sent, "none");
  EXPECT_FALSE(body.contains("grammar") || body.contains("response_format") || body.contains("structured_outputs"));
  config.constraint = Constraint::grammar;
  request.grammar.clear();
  body = json::parse(request_body(request, config, &sent));
  EXPECT_EQ(sent, "none");
  EXPECT_FALSE(body.contains("grammar"));
}

// Bytes that are not UTF-8 (a cell's or an instruction's) are sent as U+FFFD: the body is still JSON, and
// building it never throws.
TEST(LlmClient, RequestTextThatIsNotUtf8IsSentWithReplacementCharacters) {
  Config config;
  config.base_url = "http://127.0.0.1:8080/v1";
  config.model = "m";
  const json body = json::parse(request_body(ask("caf\xff"), config));
  EXPECT_EQ(body["messages"][1]["content"], "caf\xef\xbf\xbd");
}

TEST(LlmClient, RateLimitIsRetriedAfterTheServersRetryAfter) {
  test::ChatServer server;
  server.error(429, "rate_limit_exceeded", "Rate limit reached for requests", {{"retry-after", "1"}});
  server.error(429, "rate_limit_exceeded", "Rate limit reached for requests", {{"retry-after-ms", "250"}});
  server.answer("done");
  Recorder rec;
  const Response r = rec.client(loopback(server)).complete(ask());
  ASSERT_EQ(r.outcome, Outcome::ok) << r.summary();
  EXPECT_EQ(r.content, "done");
  EXPECT_EQ(r.attempts, 3);
  EXPECT_EQ(rec.waits, (std::vector<std::chrono::milliseconds>{1000ms, 250ms}));
  ASSERT_EQ(rec.log.size(), 2u);
  EXPECT_NE(rec.log[0].find("HTTP 429"), std::string::npos) << rec.log[0];
  EXPECT_EQ(server.requests().size(), 3u);
}

TEST(LlmClient, ServerErrorsBackOffExponentiallyThenGiveUpWithTheStatus) {
  test::ChatServer server;
  for (int i = 0; i < 3; ++i) server.error(500, "server_error", "The server had an error while processing your request");
  Recorder rec;
  const Response r = rec.client(loopback(server)).complete(ask());
  EXPECT_EQ(r.outcome, Outcome::http_error);
  EXPECT_EQ(r.http_status, 500);
  EXPECT_EQ(r.error_type, "server_error");
  EXPECT_EQ(r.attempts, 3);
  ASSERT_EQ(rec.waits.size(), 2u);
  // 100 ms then 200 ms, each shortened by at most a quarter of jitter
  EXPECT_GE(rec.waits[0], 75ms);
  EXPECT_LE(rec.waits[0], 100ms);
  EXPECT_GE(rec.waits[1], 150ms);
  EXPECT_LE(rec.waits[1], 200ms);
  EXPECT_NE(r.summary().find("HTTP 500"), std::string::npos) << r.summary();
}

TEST(LlmClient, OverloadedServerRecoversOnTheSecondAttempt) {
  test::ChatServer server;
  server.reply({.status = 503, .body = R"({"error":{"code":503,"message":"Loading model","type":"unavailable_error"}})"});
  server.answer("ready");
  Recorder rec;
  const Response r = rec.client(loopback(server)).complete(ask());
  ASSERT_TRUE(r.ok()) << r.summary();
  EXPECT_EQ(r.attempts, 2);
}

TEST(LlmClient, FailuresThatRetryingCannotFixAreNotRetried) {
  struct Case {
    int status;
    std::string type;
    std::string message;
    Outcome outcome;
  };
  const std::vector<Case> cases = {
      {401, "invalid_request_error", "Incorrect API key provided.", Outcome::unauthorized},
      {403, "permission_error", "Country, region, or territory not supported", Outcome::unauthorized},
      {429, "insufficient_quota", "You exceeded your current quota, please check your plan", Outcome::quota_exceeded},
      {400, "context_length_exceeded", "This model's maximum context length is 4097 tokens", Outcome::context_too_long},
      {400, "exceed_context_size_error", "the request exceeds the available context size", Outcome::context_too_long},
      {400, "invalid_request_error", "Unrecognized request argument supplied: grammar", Outcome::http_error},
      {404, "not_found_error", "The model does not exist", Outcome::http_error},
  };
  for (const Case& c : cases) {
    test::ChatServer server;
    server.error(c.status, c.type, c.message);
    server.answer("never sent");
    Recorder rec;
    const Response r = rec.client(loopback(server)).complete(ask());
    EXPECT_EQ(r.outcome, c.outcome) << c.status << " " << c.type << ": " << r.summary();
    EXPECT_EQ(r.http_status, c.status);
    EXPECT_EQ(r.attempts, 1) << c.type;
    EXPECT_EQ(r.message, c.message);
    EXPECT_TRUE(rec.waits.empty());
    EXPECT_EQ(server.pending(), 1u);
  }
}

TEST(LlmClient, OllamaAndOldVllmErrorShapesAreRead) {
  test::ChatServer server;
  server.reply({.status = 404, .body = R"({"error":"model \"llama9\" not found, try pulling it first"})"});
  server.reply({.status = 400, .body = R"({"object":"error","message":"bad schema","type":"BadRequestError","code":400})"});
  Recorder rec;
  Client client = rec.client(loopback(server));
  Response r = client.complete(ask());
  EXPECT_EQ(r.outcome, Outcome::http_error);
  EXPECT_EQ(r.message, "model \"llama9\" not found, try pulling it first");
  r = client.complete(ask());
  EXPECT_EQ(r.outcome, Outcome::http_error);
  EXPECT_EQ(r.error_type, "BadRequestError");
  EXPECT_EQ(r.message, "bad schema");
}

TEST(LlmClient, HangPastTheTimeoutIsATimeoutAndNotRetried) {
  test::ChatServer server;
  server.reply({.status = 200, .body = "{}", .delay = 30s});  // ended by the server's shutdown
  Config config = loopback(server);
  config.request_timeout = 300ms;
  Recorder rec;
  const Response r = rec.client(config).complete(ask());
  EXPECT_EQ(r.outcome, Outcome::timeout) << r.summary();
  EXPECT_EQ(r.http_status, 0);
  EXPECT_EQ(r.attempts, 1);
  EXPECT_TRUE(rec.waits.empty());
}

TEST(LlmClient, LengthCutIsTruncatedAndKeepsTheText) {
  test::ChatServer server;
  server.answer_with({.content = "def recovery_x():\n    toolset.add_node(planning_node, \"a\"", .finish_reason = "length"});
  Recorder rec;
  const Response r = rec.client(loopback(server)).complete(ask());
  EXPECT_EQ(r.outcome, Outcome::truncated);
  EXPECT_EQ(r.finish_reason, "length");
  EXPECT_EQ(r.content, "def recovery_x():\n    toolset.add_node(planning_node, \"a\"");
  EXPECT_EQ(r.usage.completion_tokens, 4);
}

TEST(LlmClient, RefusalAndContentFilterAreRefused) {
  test::ChatServer server;
  server.answer_with({.content = "", .refusal = "I can't help with that."});
  server.answer_with({.content = "", .finish_reason = "content_filter"});
  Recorder rec;
  Client client = rec.client(loopback(server));
  Response r = client.complete(ask());
  EXPECT_EQ(r.outcome, Outcome::refused);
  EXPECT_EQ(r.message, "I can't help with that.");
  r = client.complete(ask());
  EXPECT_EQ(r.outcome, Outcome::refused);
  EXPECT_EQ(r.finish_reason, "content_filter");
}

TEST(LlmClient, BodiesThatAreNoChatCompletionAreMalformed) {
  const std::vector<std::string> bodies = {
      R"({"id": "x", "choices": [{"message": {"content": "def f():)",  // cut in the middle
      "<html><body>502 Bad Gateway</body></html>",
      R"({"id": "x", "object": "chat.completion", "choices": []})",
      R"({"choices": [{"finish_reason": "stop"}]})",
      R"({"choices": [{"message": {"role": "assistant", "content": null}, "finish_reason": "stop"}]})",
      R"([1, 2, 3])",
      "",
  };
  for (const std::string& body : bodies) {
    test::ChatServer server;
    server.reply({.status = 200, .body = body});
    Recorder rec;
    const Response r = rec.client(loopback(server)).complete(ask());
    EXPECT_EQ(r.outcome, Outcome::malformed) << body;
    EXPECT_EQ(r.attempts, 1);
    EXPECT_FALSE(r.message.empty());
  }
}

TEST(LlmClient, RefusedConnectionIsRetriedThenConnectionFailed) {
  int port = 0;
  {
    test::ChatServer server;  // a port that was just free and is closed again
    port = std::stoi(server.base_url().substr(std::string("http://127.0.0.1:").size()));
  }
  Config config;
  config.base_url = "http://127.0.0.1:" + std::to_string(port) + "/v1";
  config.model = "m";
  config.max_retries = 1;
  config.initial_backoff = 10ms;
  Recorder rec;
  const Response r = rec.client(config).complete(ask());
  EXPECT_EQ(r.outcome, Outcome::connection_failed) << r.summary();
  EXPECT_EQ(r.attempts, 2);
  EXPECT_EQ(rec.waits.size(), 1u);
  EXPECT_FALSE(r.message.empty());
}

TEST(LlmClient, RetryDecisionHonoursShouldRetryAndIgnoresWaitsPastAMinute) {
  Config config;
  config.initial_backoff = 500ms;
  config.max_backoff = 8s;
  config.max_retries = 10;
  HttpReply reply{.status = 500, .headers = {{"x-should-retry", "false"}}};
  EXPECT_FALSE(retry_decision(reply, config, 0, 0).retry);
  reply = {.status = 400, .headers = {{"x-should-retry", "true"}}};
  EXPECT_TRUE(retry_decision(reply, config, 0, 0).retry);
  reply = {.status = 429, .headers = {{"retry-after", "3600"}}};  // an hour: back off as usual instead
  EXPECT_EQ(retry_decision(reply, config, 0, 0).wait, 500ms);
  EXPECT_EQ(retry_decision(reply, config, 3, 0).wait, 4000ms);
  EXPECT_EQ(retry_decision(reply, config, 1, 1.0).wait, 750ms);
  EXPECT_EQ(retry_decision(reply, config, 6, 0).wait, 8000ms);  // capped
  EXPECT_FALSE(retry_decision(reply, config, 10, 0).retry);     // no retries left
  reply = {.status = 0, .timed_out = true};
  EXPECT_FALSE(retry_decision(reply, config, 0, 0).retry);
  reply = {.status = 408};
  EXPECT_TRUE(retry_decision(reply, config, 0, 0).retry);
  reply = {.status = 409};
  EXPECT_TRUE(retry_decision(reply, config, 0, 0).retry);
}

// Everything the client produces — log lines, every field of every outcome, the process's standard output and
// error — is searched for the key, over every scripted failure, including a server that quotes the key back.
TEST(LlmClient, TheKeyAppearsInNoOutputLogOrOutcome) {
  test::ChatServer server;
  const std::string key(test_key);
  server.error(401, "invalid_request_error", "Incorrect API key provided: " + key + ". You can find your key at ...");
  server.error(429, "rate_limit_exceeded", "Rate limit for key " + key, {{"retry-after-ms", "1"}});
  server.error(500, "server_error", "failed for " + key);
  server.error(500, "server_error", "failed again for " + key);
  server.reply({.status = 200, .body = "not json, but the key: " + key});
  server.reply({.status = 502, .body = "<html>" + key + "</html>"});
  server.reply({.status = 502, .body = "<html>" + key + "</html>"});
  server.reply({.status = 502, .body = "<html>" + key + "</html>"});
  server.answer_with({.content = "", .refusal = "no, " + key});
  server.answer_with({.content = "cut " + key, .finish_reason = "length"});
  server.reply({.status = 200, .body = "{}", .delay = 30s});
  Recorder rec;
  Config config = loopback(server);
  config.request_timeout = 300ms;
  Client client = rec.client(config);
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  std::vector<Response> responses;
  for (int i = 0; i < 7; ++i) responses.push_back(client.complete(ask()));
  const std::string out = testing::internal::GetCapturedStdout() + testing::internal::GetCapturedStderr();
  std::string everything = out + config.describe();
  for (const std::string& line : rec.log) everything += line + "\n";
  std::map<Outcome, int> seen;
  for (const Response& r : responses) {
    ++seen[r.outcome];
    everything += r.summary() + r.message + r.error_type + r.model + r.finish_reason + r.system_fingerprint +
                  r.content;
  }
  EXPECT_EQ(everything.find(key), std::string::npos) << everything;
  EXPECT_NE(everything.find("[redacted]"), std::string::npos);
  EXPECT_EQ(seen[Outcome::unauthorized], 1);
  EXPECT_EQ(seen[Outcome::http_error], 2);  // 429 then 500 twice; 502 three times
  EXPECT_EQ(seen[Outcome::malformed], 1);
  EXPECT_EQ(seen[Outcome::refused], 1);
  EXPECT_EQ(seen[Outcome::truncated], 1);
  EXPECT_EQ(seen[Outcome::timeout], 1);
}

}  // namespace
}  // namespace mend::llm
