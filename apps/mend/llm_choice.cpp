#include "llm_choice.hpp"

#include "seconds_option.hpp"

#include <mend/llm/config.hpp>
#include <mend/model/number.hpp>

#include <iostream>

namespace mend::cli {

void add_llm_options(CLI::App& app, LlmArgs& a) {
  app.add_option("--llm-url", a.url, "Chat Completions base URL (overrides OPENAI_BASE_URL), e.g. http://127.0.0.1:8080/v1");
  app.add_option("--llm-model", a.model, "Model name (overrides MEND_LLM_MODEL)");
  app.add_flag("--offline", a.offline, "Do not ask an LLM even when one is configured");
  app.add_option("--repair-rounds", a.repair_rounds, "LLM requests after the first, each sent the problems of the last answer")
      ->check(CLI::Range(0, 10))
      ->capture_default_str();
  app.add_option("--temperature", a.temperature, "LLM sampling temperature")->check(number_option(0, 2))->capture_default_str();
  app.add_option("--llm-seed", a.seed, "LLM sampling seed, for servers that honour one");
}

std::expected<void, model::Error> GeneratorChoice::configure(const LlmArgs& args) {
  args_ = args;
  auto config = llm::configure({args.url, args.model});
  if (!config) return std::unexpected(config.error());
  if (*config && !args.offline) client_ = std::make_unique<llm::Client>(**config);
  return {};
}

const generate::Generator& GeneratorChoice::generator(generate::LlmFormat format, const generate::Generator& offline) {
  if (!client_) {
    offline_names_.emplace_back(offline.name());
    return offline;
  }
  return generators_.emplace_back(
      format, *client_,
      generate::LlmOptions{.repair_rounds = args_.repair_rounds, .temperature = args_.temperature, .seed = args_.seed},
      &offline);
}

const generate::Generator* GeneratorChoice::llm_only(generate::LlmFormat format) {
  if (!client_) return nullptr;
  return &generators_.emplace_back(
      format, *client_,
      generate::LlmOptions{.repair_rounds = args_.repair_rounds, .temperature = args_.temperature, .seed = args_.seed});
}

void GeneratorChoice::announce(const std::string& command) const {
  if (client_ || args_.offline || offline_names_.empty()) return;
  std::string names;
  for (const auto& n : offline_names_) names += (names.empty() ? "the " : " and the ") + n + " generator";
  std::cerr << command << ": " << llm::not_configured_message(names) << "\n";
}

}  // namespace mend::cli
