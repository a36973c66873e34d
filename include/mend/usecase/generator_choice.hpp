#pragma once
// Which generator answers a use case that produces procedures (docs/llm.md): with an LLM configured (the
// environment, or the settings) and `offline` not asked for, each offline generator is wrapped in the LLM
// generator of a format, with the offline one as its fallback; otherwise the offline generator answers, and
// the front end tells its user so with offline_notice().
#include <mend/generate/llm_generator.hpp>
#include <mend/model/diagnostic.hpp>

#include <deque>
#include <expected>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace mend::usecase {

// The LLM settings a user gives; empty strings take the environment's (OPENAI_BASE_URL, MEND_LLM_MODEL).
struct LlmSettings {
  std::string url;
  std::string model;
  bool offline = false;
  int repair_rounds = 2;
  double temperature = 0;
  std::optional<long long> seed;
};

class GeneratorChoice {
 public:
  // Reads the configuration; an error (a bad URL, no model) is a usage error naming the variable or setting.
  std::expected<void, model::Error> configure(const LlmSettings& settings);
  // The generator to use for `format` with `offline` as the fallback (the same object while this lives);
  // without an LLM, `offline`.
  const generate::Generator& generator(generate::LlmFormat format, const generate::Generator& offline);
  // The LLM generator of `format` alone, with no fallback (to score the LLM by itself); null without an LLM.
  const generate::Generator* llm_only(generate::LlmFormat format);
  [[nodiscard]] bool has_llm() const { return client_ != nullptr; }
  // Without an LLM (and unless offline was asked for), the sentence naming the offline generators that answer
  // instead; nothing otherwise.
  [[nodiscard]] std::optional<std::string> offline_notice() const;

 private:
  [[nodiscard]] generate::LlmOptions llm_options() const;

  LlmSettings settings_;
  std::unique_ptr<llm::Client> client_;
  std::deque<generate::LlmGenerator> generators_;  // stable addresses
  std::vector<std::string> offline_names_;
};

}  // namespace mend::usecase
