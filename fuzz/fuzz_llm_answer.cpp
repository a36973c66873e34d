// libFuzzer target: the Chat Completions answer reader (llm::interpret) on arbitrary replies. An input is an
// HTTP status on its first line, then the body; every "@KEY@" in it becomes the API key, as a hostile server
// would quote it back. Whatever the reply, the outcome must quote the server's text without the key, without
// control characters and bounded in length, and the answer text must not hold the key.
#include "fuzz_require.hpp"

#include <mend/llm/chat.hpp>

#include <string>
#include <string_view>

namespace {

constexpr std::string_view key = "sk-fuzz-4c1d9e0b7a2f";

bool quoted(const std::string& text, std::size_t max_bytes) {
  if (text.find(key) != std::string::npos || text.size() > max_bytes) return false;
  for (char c : text)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) return false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  std::string_view input(reinterpret_cast<const char*>(data), size);
  mend::llm::HttpReply reply;
  const std::size_t line_end = input.find('\n');
  const std::string_view status = input.substr(0, line_end);
  if (status.size() == 3 && status.find_first_not_of("0123456789") == std::string_view::npos) {
    reply.status = std::stoi(std::string(status));
    input.remove_prefix(line_end + 1);
  } else {
    reply.status = 200;
  }
  reply.body = std::string(input);
  for (std::size_t at = reply.body.find("@KEY@"); at != std::string::npos; at = reply.body.find("@KEY@", at))
    reply.body.replace(at, 5, key);
  if (reply.body.size() > mend::llm::answer_limit) return 0;  // the transport never hands on more

  const mend::llm::Response r = mend::llm::interpret(reply, mend::llm::Secret(std::string(key)));
  using mend::fuzz::require;
  require(quoted(r.model, 300), "model quoted");
  require(quoted(r.system_fingerprint, 300), "system_fingerprint quoted");
  require(quoted(r.finish_reason, 200), "finish_reason quoted");
  require(quoted(r.error_type, 200), "error type quoted");
  require(quoted(r.message, 700), "message quoted");
  require(quoted(r.summary(), 1500), "summary quoted");
  require(r.content.find(key) == std::string::npos, "the answer text holds no key");
  require(r.ok() == (r.outcome == mend::llm::Outcome::ok), "ok() agrees with the outcome");
  require(r.ok() || reply.status == 200 || r.content.empty(), "an HTTP failure gives no answer text");
  return 0;
}
