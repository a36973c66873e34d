#pragma once
// What the commands that produce procedures share about the LLM (docs/llm.md): the options (--llm-url,
// --llm-model, --offline, --repair-rounds, --temperature, --llm-seed) and the choice they make. With an LLM
// configured (the environment, or these options) and --offline not given, each offline generator is wrapped
// in the LLM generator of a format, with the offline one as its fallback; otherwise the offline generator
// answers and one line on standard error says so.
#include <mend/generate/llm_generator.hpp>

#include <CLI/CLI.hpp>

#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace mend::cli {

struct LlmArgs {
  std::string url;
  std::string model;
  bool offline = false;
  int repair_rounds = 2;
  double temperature = 0;
  std::optional<long long> seed;
};

void add_llm_options(CLI::App& app, LlmArgs& args);

class GeneratorChoice {
 public:
  // Reads the configuration; an error (a bad URL, no model) is a usage error naming the variable or option.
  std::expected<void, model::Error> configure(const LlmArgs& args);
  // The generator to use for `format` with `offline` as the fallback (the same object while this lives);
  // without an LLM, `offline`.
  const generate::Generator& generator(generate::LlmFormat format, const generate::Generator& offline);
  // The LLM generator of `format` alone, with no fallback (to score the LLM by itself); null without an LLM.
  const generate::Generator* llm_only(generate::LlmFormat format);
  // Without an LLM (and without --offline), the one line on standard error naming the offline generators
  // `command` uses.
  void announce(const std::string& command) const;

 private:
  LlmArgs args_;
  std::unique_ptr<llm::Client> client_;
  std::deque<generate::LlmGenerator> generators_;  // stable addresses
  std::vector<std::string> offline_names_;
};

}  // namespace mend::cli
