#include "chat_server.hpp"

#include <httplib.h>
#include <nlohmann/json.hpp>

#include <sstream>
#include <stdexcept>

namespace mend::test {

using nlohmann::json;

ChatServer::ChatServer() : server_(std::make_unique<httplib::Server>()) {
  server_->Post("/v1/chat/completions", [this](const httplib::Request& req, httplib::Response& res) {
    int status = 200;
    std::string body, type;
    std::vector<std::pair<std::string, std::string>> headers;
    handle(req.body, req.get_header_value("Authorization"), status, body, type, headers);
    res.status = status;
    for (const auto& [name, value] : headers) res.set_header(name, value);
    res.set_content(body, type);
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

void ChatServer::handle(const std::string& body, const std::string& authorization, int& status, std::string& out,
                        std::string& content_type, std::vector<std::pair<std::string, std::string>>& headers) {
  std::unique_lock lock(mutex_);
  received_.push_back({body, authorization});
  content_type = "application/json";
  if (script_.empty()) {
    status = 500;
    out = R"({"error":{"message":"the test server has no scripted reply left","type":"server_error"}})";
    return;
  }
  Scripted next = std::move(script_.front());
  script_.pop_front();
  if (next.reply.delay.count() > 0) stopping_cv_.wait_for(lock, next.reply.delay, [this] { return stopping_; });
  if (!next.answer) {
    status = next.reply.status;
    out = next.reply.body;
    headers = next.reply.headers;
    return;
  }
  const json request = json::parse(body, nullptr, false);
  long long prompt_tokens = 0;
  if (request.is_object() && request.contains("messages") && request["messages"].is_array())
    for (const json& m : request["messages"])
      if (m.is_object() && m.contains("content") && m["content"].is_string())
        prompt_tokens += tokens(m["content"].get<std::string>());
  const long long completion_tokens = tokens(next.answer->content);
  json message = {{"role", "assistant"}, {"content", next.answer->content}};
  if (next.answer->refusal) message = {{"role", "assistant"}, {"content", nullptr}, {"refusal", *next.answer->refusal}};
  const json reply = {
      {"id", "chatcmpl-test-" + std::to_string(received_.size())},
      {"object", "chat.completion"},
      {"created", 1700000000},
      {"model", request.is_object() && request.contains("model") ? request["model"] : json("test-model")},
      {"system_fingerprint", "fp_mend_test"},
      {"choices", json::array({{{"index", 0}, {"message", message}, {"finish_reason", next.answer->finish_reason}}})},
      {"usage",
       {{"prompt_tokens", prompt_tokens},
        {"completion_tokens", completion_tokens},
        {"total_tokens", prompt_tokens + completion_tokens}}}};
  status = 200;
  out = reply.dump();
}

}  // namespace mend::test
