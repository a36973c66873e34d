#pragma once
// A Chat Completions server on 127.0.0.1 for the tests (cpp-httplib): it answers POST /v1/chat/completions
// with the replies it was given, in order, and keeps every request it received. Recorded answers become
// ordinary Chat Completions bodies; errors, hangs and broken bodies are replayed as they were scripted, and the
// hostile ones (huge, endless, a gzip bomb) are streamed piece by piece as the client reads them.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace httplib {
class Server;
}

namespace mend::test {

struct ScriptedReply {
  int status = 200;
  std::string body;  // sent as it is
  std::vector<std::pair<std::string, std::string>> headers;
  std::chrono::milliseconds delay{0};  // wait this long before answering (a hang, when past the timeout)
  // A body sent piece by piece instead of `body`: each call gives the next piece, nullopt at the end (one that
  // never gives nullopt makes a body that never ends). Sent chunked, or with Content-Length `length`.
  std::function<std::optional<std::string>()> stream;
  std::optional<std::size_t> length;
};

// Hostile replies, streamed: an HTTP 200 Chat Completions body whose answer is `bytes` letters (with its
// Content-Length when `declared`, else chunked); one whose answer never ends; a gzip body (Content-Encoding:
// gzip, made with zlib as it is sent) that inflates to `inflated` bytes from about a thousandth of that; and a
// gzip body that never ends and inflates to nothing (empty deflate blocks).
ScriptedReply huge_answer(std::size_t bytes, bool declared);
ScriptedReply endless_answer();
ScriptedReply gzip_bomb(std::size_t inflated);
ScriptedReply endless_empty_gzip();

// A normal answer. Usage counts words of the request's messages and of the answer, as this server's tokens.
struct Answer {
  std::string content;
  std::string finish_reason = "stop";
  std::optional<std::string> refusal;
  std::optional<std::string> model;  // reported instead of the request's model
  std::string system_fingerprint = "fp_mend_test";
};

struct ReceivedRequest {
  std::string body;
  std::string authorization;  // the header as received ("" when absent)
};

class ChatServer {
 public:
  ChatServer();  // listening on 127.0.0.1, a free port
  ~ChatServer();
  ChatServer(const ChatServer&) = delete;
  ChatServer& operator=(const ChatServer&) = delete;

  void reply(ScriptedReply);
  void answer_with(Answer);
  void answer(std::string content) { answer_with(Answer{.content = std::move(content)}); }
  // An error body in OpenAI's shape {"error": {"message", "type", "code"}}.
  void error(int status, std::string type, std::string message,
             std::vector<std::pair<std::string, std::string>> headers = {});

  [[nodiscard]] std::string base_url() const;  // "http://127.0.0.1:PORT/v1"
  [[nodiscard]] std::vector<ReceivedRequest> requests() const;
  [[nodiscard]] std::size_t pending() const;   // scripted replies not sent yet
  // Bytes of streamed bodies handed to the connections so far (what a client that stops early saved).
  [[nodiscard]] std::size_t streamed_bytes() const { return streamed_bytes_; }

  // Words in a text: the token count this server reports.
  static long long tokens(const std::string& text);

 private:
  struct Scripted {
    ScriptedReply reply;
    std::optional<Answer> answer;
  };
  // The next scripted reply (an answer made into its body) for a request.
  ScriptedReply handle(const std::string& body, const std::string& authorization);

  std::unique_ptr<httplib::Server> server_;
  std::thread thread_;
  int port_ = 0;
  mutable std::mutex mutex_;
  std::condition_variable stopping_cv_;
  bool stopping_ = false;
  std::deque<Scripted> script_;
  std::vector<ReceivedRequest> received_;
  std::atomic<std::size_t> streamed_bytes_{0};
};

}  // namespace mend::test
