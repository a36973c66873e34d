#include "llm_choice.hpp"

#include "seconds_option.hpp"

#include <iostream>

namespace mend::cli {

void add_llm_options(CLI::App& app, usecase::LlmSettings& s) {
  app.add_option("--llm-url", s.url, "Chat Completions base URL (overrides OPENAI_BASE_URL), e.g. http://127.0.0.1:8080/v1");
  app.add_option("--llm-model", s.model, "Model name (overrides MEND_LLM_MODEL)");
  app.add_flag("--offline", s.offline, "Do not ask an LLM even when one is configured");
  app.add_option("--repair-rounds", s.repair_rounds, "LLM requests after the first, each sent the problems of the last answer")
      ->check(CLI::Range(0, 10))
      ->capture_default_str();
  app.add_option("--temperature", s.temperature, "LLM sampling temperature")->check(number_option(0, 2))->capture_default_str();
  app.add_option("--llm-seed", s.seed, "LLM sampling seed, for servers that honour one");
}

void announce(const usecase::GeneratorChoice& choice, const std::string& command) {
  if (auto notice = choice.offline_notice()) std::cerr << command << ": " << *notice << "\n";
}

}  // namespace mend::cli
