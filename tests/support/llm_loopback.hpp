#pragma once
// The client configuration the LLM tests share: the loopback test server, a key to look for, short timeouts
// and backoffs (each test changes what it needs).
#include "chat_server.hpp"

#include <mend/llm/config.hpp>

#include <chrono>
#include <string>
#include <string_view>

namespace mend::test {

inline llm::Config loopback_config(const ChatServer& server, std::string_view key) {
  using namespace std::chrono_literals;
  llm::Config config;
  config.base_url = server.base_url();
  config.model = "test-model";
  config.api_key = llm::Secret(std::string(key));
  config.request_timeout = 2s;
  config.max_retries = 2;
  config.initial_backoff = 100ms;
  config.max_backoff = 400ms;
  return config;
}

}  // namespace mend::test
