#pragma once
// The command-line options of the LLM settings (docs/llm.md): --llm-url, --llm-model, --offline,
// --repair-rounds, --temperature, --llm-seed; and the one line on standard error when offline generators
// answer instead of an LLM.
#include <mend/usecase/generator_choice.hpp>

#include <CLI/CLI.hpp>

#include <string>

namespace mend::cli {

void add_llm_options(CLI::App& app, usecase::LlmSettings& settings);

// Prints "COMMAND: <notice>" on standard error when the choice has one.
void announce(const usecase::GeneratorChoice& choice, const std::string& command);

}  // namespace mend::cli
