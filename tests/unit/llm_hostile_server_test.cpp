// The Chat Completions client against a hostile loopback server: a huge, endless or gzip-bomb body ends at
// the answer limit while it arrives (so in bounded memory and time, and without a retry); everything the server
// reports is quoted without the key, without control characters and bounded; a key that would inject header
// lines is never sent.
#include "chat_server.hpp"
#include "llm_loopback.hpp"

#include <mend/llm/chat.hpp>

#include <gtest/gtest.h>

#include <sys/resource.h>

#include <iostream>

namespace mend::llm {
namespace {

using namespace std::chrono_literals;

constexpr std::string_view test_key = "sk-hostile-5d1e9b27c04f8a3e";

Config loopback(const test::ChatServer& server) {
  Config config = test::loopback_config(server, test_key);
  config.request_timeout = 60s;  // the limits, not the timeout, must end these
  return config;
}

Request ask() { return Request{.messages = {{"user", "Write the procedure."}}}; }

long peak_rss_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024;
}

// One hostile reply, sent once (a retry would find no second one): it must end as too-large, quickly, with
// what was counted, the limit and the fix in the message, having made the server stop long before it had sent
// everything. (Uncompressed, the bytes received and decoded differ only by the chunk framing, so either count
// may be the one that passes first.)
void expect_stopped_at_the_limit(test::ScriptedReply reply, std::string_view counted) {
  test::ChatServer server;
  server.reply(std::move(reply));
  const auto start = std::chrono::steady_clock::now();
  const Response r = Client(loopback(server)).complete(ask());
  const auto elapsed = std::chrono::steady_clock::now() - start;
  EXPECT_EQ(r.outcome, Outcome::too_large) << r.summary();
  EXPECT_EQ(r.attempts, 1) << "a server that sent too much is not asked again";
  EXPECT_EQ(server.requests().size(), 1u);
  EXPECT_NE(r.message.find(std::string(counted)), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("passed the limit of 1048576 bytes"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("honours max_tokens"), std::string::npos) << r.message;
  EXPECT_TRUE(r.content.empty());
  EXPECT_LT(server.streamed_bytes(), std::size_t{64} << 20) << "the client kept reading";
  std::cout << "  " << to_string(r.outcome) << " after " << server.streamed_bytes() << " bytes streamed, "
            << std::chrono::duration_cast<std::chrono::milliseconds>(elapsed).count() << " ms, peak RSS "
            << peak_rss_mib() << " MiB\n";
}

TEST(LlmHostileServer, AHundredMegabyteAnswerStopsAtTheLimit) {
  expect_stopped_at_the_limit(test::huge_answer(100'000'000, false), "the answer, ");
}

TEST(LlmHostileServer, ADeclaredHundredMegabyteAnswerIsRefusedBeforeItsBody) {
  expect_stopped_at_the_limit(test::huge_answer(100'000'000, true), "the answer's declared length (Content-Length)");
}

TEST(LlmHostileServer, ABodyThatNeverEndsStopsAtTheLimit) {
  expect_stopped_at_the_limit(test::endless_answer(), "the answer, ");
}

TEST(LlmHostileServer, AGzipBombStopsAtTheLimitOfDecodedBytes) {
  expect_stopped_at_the_limit(test::gzip_bomb(std::size_t{8} << 30), "the answer, decoded,");
}

TEST(LlmHostileServer, ACompressedBodyThatNeverEndsNorInflatesStopsAtTheLimitOfReceivedBytes) {
  expect_stopped_at_the_limit(test::endless_empty_gzip(), "the answer, as received,");
}

TEST(LlmHostileServer, AFloodOfHeaderLinesStopsAtItsLimit) {
  test::ScriptedReply reply{.body = "{}"};
  for (int i = 0; i < 2000; ++i) reply.headers.emplace_back("x-filler-" + std::to_string(i), std::string(60, 'h'));
  test::ChatServer server;
  server.reply(std::move(reply));
  const Response r = Client(loopback(server)).complete(ask());
  EXPECT_EQ(r.outcome, Outcome::too_large) << r.summary();
  EXPECT_NE(r.message.find("the header lines of the answer passed the limit of 65536 bytes"), std::string::npos)
      << r.message;
}

TEST(LlmHostileServer, AnAnswerJustUnderTheLimitIsRead) {
  test::ChatServer server;
  server.reply(test::huge_answer(answer_limit - 4096, false));  // room for the JSON around it and the chunk framing
  const Response r = Client(loopback(server)).complete(ask());
  ASSERT_EQ(r.outcome, Outcome::ok) << r.summary();
  EXPECT_EQ(r.content.size(), answer_limit - 4096);
}

// A gzip answer that inflates to less than the limit is decoded as usual: gzip stays advertised.
TEST(LlmHostileServer, ACompressedAnswerUnderTheLimitIsDecoded) {
  test::ChatServer server;
  server.reply(test::gzip_bomb(500'000));
  const Response r = Client(loopback(server)).complete(ask());
  ASSERT_EQ(r.outcome, Outcome::ok) << r.summary();
  EXPECT_EQ(r.content, std::string(500'000, '0'));
}

// What a server reports and the client hands on (model, system_fingerprint, finish_reason, error type and
// message) is quoted: no key, no control character, a bounded length.
void expect_quoted(const std::string& text, std::string_view field) {
  EXPECT_EQ(text.find(test_key), std::string::npos) << field << ": " << text;
  for (char c : text) EXPECT_GE(static_cast<unsigned char>(c), 0x20) << field << " holds a control character";
  EXPECT_LE(text.size(), 400u) << field;
}

TEST(LlmHostileServer, ReportedFieldsCarryNeitherTheKeyNorControlTextAndAreBounded) {
  const std::string key(test_key);
  const std::string hostile = "m-" + key + "\r\nX-Injected: yes\x1b[31m" + std::string(100'000, 'z');
  test::ChatServer server;
  server.answer_with({.content = "fine", .finish_reason = "stop", .model = hostile, .system_fingerprint = hostile});
  server.answer_with({.content = "cut", .finish_reason = hostile});
  server.error(400, hostile, hostile);
  Config config = loopback(server);
  config.max_retries = 0;
  const Client client(config);
  for (int i = 0; i < 3; ++i) {
    const Response r = client.complete(ask());
    expect_quoted(r.model, "model");
    expect_quoted(r.system_fingerprint, "system_fingerprint");
    expect_quoted(r.finish_reason, "finish_reason");
    expect_quoted(r.error_type, "error_type");
    expect_quoted(r.message, "message");
    expect_quoted(r.summary(), "summary");
    if (i == 0) {
      ASSERT_EQ(r.outcome, Outcome::ok) << r.summary();
      EXPECT_TRUE(r.model.starts_with("m-[redacted]\\r\\nX-Injected: yes\\x1b[31mzzz")) << r.model;
    }
  }
}

// A key cut in half by the bound, or split by a control character, leaves no part of itself either.
TEST(LlmHostileServer, QuotingRedactsBeforeAndAfterTheCut) {
  const Secret key{std::string(test_key)};
  const std::string quoted = key.quote(std::string(190, 'x') + std::string(test_key), 200);
  EXPECT_EQ(quoted.find(test_key.substr(0, 8)), std::string::npos) << quoted;
  EXPECT_EQ(key.quote("a\n" + std::string(test_key), 200), "a\\n[redacted]");
}

TEST(LlmHostileServer, AKeyWithLineBreaksIsNeverSent) {
  test::ChatServer server;
  server.answer("ok");
  Config config = loopback(server);
  config.api_key = Secret("sk-a\r\nX-Injected: yes");
  const Response r = Client(config).complete(ask());
  EXPECT_EQ(r.outcome, Outcome::connection_failed);
  EXPECT_NE(r.message.find("no request was sent"), std::string::npos) << r.message;
  EXPECT_EQ(r.message.find("X-Injected"), std::string::npos) << r.message;
  EXPECT_TRUE(server.requests().empty());
}

}  // namespace
}  // namespace mend::llm
