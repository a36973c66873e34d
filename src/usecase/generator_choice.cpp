#include <mend/usecase/generator_choice.hpp>

#include <mend/llm/config.hpp>

namespace mend::usecase {

std::expected<void, model::Error> GeneratorChoice::configure(const LlmSettings& settings) {
  settings_ = settings;
  auto config = llm::configure({settings.url, settings.model});
  if (!config) return std::unexpected(config.error());
  if (*config && !settings.offline) client_ = std::make_unique<llm::Client>(**config);
  return {};
}

generate::LlmOptions GeneratorChoice::llm_options() const {
  return {.repair_rounds = settings_.repair_rounds, .temperature = settings_.temperature, .seed = settings_.seed};
}

const generate::Generator& GeneratorChoice::generator(generate::LlmFormat format, const generate::Generator& offline) {
  if (!client_) {
    offline_names_.emplace_back(offline.name());
    return offline;
  }
  return generators_.emplace_back(format, *client_, llm_options(), &offline);
}

const generate::Generator* GeneratorChoice::llm_only(generate::LlmFormat format) {
  if (!client_) return nullptr;
  return &generators_.emplace_back(format, *client_, llm_options());
}

std::optional<std::string> GeneratorChoice::offline_notice() const {
  if (client_ || settings_.offline || offline_names_.empty()) return std::nullopt;
  std::string names;
  for (const auto& n : offline_names_) names += (names.empty() ? "the " : " and the ") + n + " generator";
  return llm::not_configured_message(names);
}

}  // namespace mend::usecase
