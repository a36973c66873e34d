#pragma once
// A Chat Completions server on 127.0.0.1 for the tests (cpp-httplib): it answers POST /v1/chat/completions
// with the replies it was given, in order, and keeps every request it received. Recorded answers become
// ordinary Chat Completions bodies; errors, hangs and broken bodies are replayed as they were scripted.
#include <chrono>
#include <condition_variable>
#include <deque>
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
};

// A normal answer. Usage counts words of the request's messages and of the answer, as this server's tokens.
struct Answer {
  std::string content;
  std::string finish_reason = "stop";
  std::optional<std::string> refusal;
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

  // Words in a text: the token count this server reports.
  static long long tokens(const std::string& text);

 private:
  struct Scripted {
    ScriptedReply reply;
    std::optional<Answer> answer;
  };
  void handle(const std::string& body, const std::string& authorization, int& status, std::string& out,
              std::string& content_type, std::vector<std::pair<std::string, std::string>>& headers);

  std::unique_ptr<httplib::Server> server_;
  std::thread thread_;
  int port_ = 0;
  mutable std::mutex mutex_;
  std::condition_variable stopping_cv_;
  bool stopping_ = false;
  std::deque<Scripted> script_;
  std::vector<ReceivedRequest> received_;
};

}  // namespace mend::test
