#include "chat_server.hpp"

#include <httplib.h>
#include <nlohmann/json.hpp>
#include <zlib.h>

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace mend::test {

using nlohmann::json;

namespace {

// A Chat Completions body around an answer of letters: what comes before them and what after.
const std::string answer_head =
    R"({"id":"chatcmpl-huge","object":"chat.completion","created":1700000000,"model":"test-model",)"
    R"("choices":[{"index":0,"message":{"role":"assistant","content":")";
const std::string answer_tail = R"("},"finish_reason":"stop"}]})";
constexpr std::size_t piece_bytes = 64 << 10;

// The head, then `letters` letters piece by piece (for ever when nullopt), then the tail.
std::function<std::optional<std::string>()> letters_body(std::optional<std::size_t> letters) {
  auto sent = std::make_shared<std::size_t>(0);
  auto stage = std::make_shared<int>(0);  // 0 head, 1 letters, 2 tail, 3 done
  return [=]() -> std::optional<std::string> {
    switch (*stage) {
      case 0: *stage = 1; return answer_head;
      case 1: {
        const std::size_t n = letters ? std::min(piece_bytes, *letters - *sent) : piece_bytes;
        *sent += n;
        if (letters && *sent >= *letters) *stage = 2;
        return std::string(n, 'a');
      }
      case 2: *stage = 3; return answer_tail;
      default: return std::nullopt;
    }
  };
}

// A gzip stream made as it is sent: the head, then `letters` '0' characters fed to zlib in 1 MiB steps and the
// tail; or, when nullopt, empty stored deflate blocks for ever (each 5 bytes that inflate to nothing).
std::function<std::optional<std::string>()> gzip_body(std::optional<std::size_t> letters) {
  struct Deflater {
    z_stream z{};
    std::size_t fed = 0;
    bool finished = false;
    Deflater() {
      if (deflateInit2(&z, 9, Z_DEFLATED, 15 + 16, 9, Z_DEFAULT_STRATEGY) != Z_OK)
        throw std::runtime_error("zlib could not start");
    }
    ~Deflater() { deflateEnd(&z); }
    std::string feed(const std::string& input, int flush) {
      z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(input.data()));
      z.avail_in = static_cast<uInt>(input.size());
      std::string out;
      char buffer[16384];
      do {
        z.next_out = reinterpret_cast<Bytef*>(buffer);
        z.avail_out = sizeof buffer;
        deflate(&z, flush);
        out.append(buffer, sizeof buffer - z.avail_out);
      } while (z.avail_out == 0);
      return out;
    }
  };
  auto d = std::make_shared<Deflater>();
  auto head_sent = std::make_shared<bool>(false);
  return [=]() -> std::optional<std::string> {
    if (d->finished) return std::nullopt;
    if (!*head_sent) {
      *head_sent = true;
      return d->feed(answer_head, Z_SYNC_FLUSH);  // byte-aligned after it, so raw blocks may follow
    }
    if (!letters) {
      std::string blocks;
      while (blocks.size() < piece_bytes) blocks.append("\x00\x00\x00\xff\xff", 5);  // not final, stored, length 0
      return blocks;
    }
    if (d->fed < *letters) {
      const std::size_t n = std::min<std::size_t>(1 << 20, *letters - d->fed);
      d->fed += n;
      return d->feed(std::string(n, '0'), Z_NO_FLUSH);
    }
    d->finished = true;
    return d->feed(answer_tail, Z_FINISH);
  };
}

}  // namespace

ScriptedReply huge_answer(std::size_t bytes, bool declared) {
  ScriptedReply r{.stream = letters_body(bytes)};
  if (declared) r.length = answer_head.size() + bytes + answer_tail.size();
  return r;
}

ScriptedReply endless_answer() { return {.stream = letters_body(std::nullopt)}; }

ScriptedReply gzip_bomb(std::size_t inflated) {
  return {.headers = {{"Content-Encoding", "gzip"}}, .stream = gzip_body(inflated)};
}

ScriptedReply endless_empty_gzip() {
  return {.headers = {{"Content-Encoding", "gzip"}}, .stream = gzip_body(std::nullopt)};
}

ChatServer::ChatServer() : server_(std::make_unique<httplib::Server>()) {
  server_->Post("/v1/chat/completions", [this](const httplib::Request& req, httplib::Response& res) {
    ScriptedReply reply = handle(req.body, req.get_header_value("Authorization"));
    res.status = reply.status;
    for (const auto& [name, value] : reply.headers) res.set_header(name, value);
    if (!reply.stream) {
      res.set_content(reply.body, "application/json");
      return;
    }
    // A content type cpp-httplib does not compress by itself: the stream is sent exactly as made.
    const std::string type = "application/json; charset=utf-8";
    auto next = std::move(reply.stream);
    const auto send = [this, next](httplib::DataSink& sink) {
      {
        std::lock_guard lock(mutex_);
        if (stopping_) return false;
      }
      const auto piece = next();
      if (!piece) {
        sink.done();
        return true;
      }
      if (piece->empty()) return true;
      if (!sink.write(piece->data(), piece->size())) return false;
      streamed_bytes_ += piece->size();
      return true;
    };
    if (reply.length)
      res.set_content_provider(*reply.length, type, [send](std::size_t, std::size_t, httplib::DataSink& sink) { return send(sink); });
    else
      res.set_chunked_content_provider(type, [send](std::size_t, httplib::DataSink& sink) { return send(sink); });
  });
  port_ = server_->bind_to_any_port("127.0.0.1");
  if (port_ <= 0) throw std::runtime_error("the test chat server could not bind to 127.0.0.1");
  thread_ = std::thread([this] { server_->listen_after_bind(); });
  while (!server_->is_running()) std::this_thread::yield();  // listen_after_bind has not begun yet
}

ChatServer::~ChatServer() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  stopping_cv_.notify_all();  // ends a scripted hang at once
  server_->stop();
  thread_.join();
}

void ChatServer::reply(ScriptedReply reply) {
  std::lock_guard lock(mutex_);
  script_.push_back({std::move(reply), std::nullopt});
}

void ChatServer::answer_with(Answer answer) {
  std::lock_guard lock(mutex_);
  script_.push_back({{}, std::move(answer)});
}

void ChatServer::error(int status, std::string type, std::string message,
                       std::vector<std::pair<std::string, std::string>> headers) {
  const json body = {{"error", {{"message", message}, {"type", type}, {"code", type}, {"param", nullptr}}}};
  reply({.status = status, .body = body.dump(), .headers = std::move(headers)});
}

std::string ChatServer::base_url() const { return "http://127.0.0.1:" + std::to_string(port_) + "/v1"; }

std::vector<ReceivedRequest> ChatServer::requests() const {
  std::lock_guard lock(mutex_);
  return received_;
}

std::size_t ChatServer::pending() const {
  std::lock_guard lock(mutex_);
  return script_.size();
}

long long ChatServer::tokens(const std::string& text) {
  std::istringstream in(text);
  long long count = 0;
  for (std::string word; in >> word;) ++count;
  return count;
}

ScriptedReply ChatServer::handle(const std::string& body, const std::string& authorization) {
  std::unique_lock lock(mutex_);
  received_.push_back({body, authorization});
  if (script_.empty())
    return {.status = 500,
            .body = R"({"error":{"message":"the test server has no scripted reply left","type":"server_error"}})"};
  Scripted next = std::move(script_.front());
  script_.pop_front();
  if (next.reply.delay.count() > 0) stopping_cv_.wait_for(lock, next.reply.delay, [this] { return stopping_; });
  if (!next.answer) return std::move(next.reply);
  const json request = json::parse(body, nullptr, false);
  long long prompt_tokens = 0;
  if (request.is_object() && request.contains("messages") && request["messages"].is_array())
    for (const json& m : request["messages"])
      if (m.is_object() && m.contains("content") && m["content"].is_string())
        prompt_tokens += tokens(m["content"].get<std::string>());
  const long long completion_tokens = tokens(next.answer->content);
  json message = {{"role", "assistant"}, {"content", next.answer->content}};
  if (next.answer->refusal) message = {{"role", "assistant"}, {"content", nullptr}, {"refusal", *next.answer->refusal}};
  const json model = next.answer->model ? json(*next.answer->model)
                     : request.is_object() && request.contains("model") ? request["model"]
                                                                         : json("test-model");
  const json reply = {
      {"id", "chatcmpl-test-" + std::to_string(received_.size())},
      {"object", "chat.completion"},
      {"created", 1700000000},
      {"model", model},
      {"system_fingerprint", next.answer->system_fingerprint},
      {"choices", json::array({{{"index", 0}, {"message", message}, {"finish_reason", next.answer->finish_reason}}})},
      {"usage",
       {{"prompt_tokens", prompt_tokens},
        {"completion_tokens", completion_tokens},
        {"total_tokens", prompt_tokens + completion_tokens}}}};
  return {.status = 200, .body = reply.dump(-1, ' ', false, json::error_handler_t::replace)};
}

}  // namespace mend::test
