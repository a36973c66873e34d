#pragma once
// The LLM generators (docs/generation.md, "LLM generators"): code-to-code, language-to-code and the tree
// baseline, over one Chat Completions client. Each sends the prompt of prompt.hpp with the cell-specific grammar
// or schema (as the client's constraint allows), reads the answer with the extractor (the answer is data:
// parsed by mend's own parsers, never run), validates every procedure in it against the cell, and when none is
// valid sends the problems back for up to `repair_rounds` more requests. Every request is one recorded
// attempt. When the model gives no valid procedure, or the server fails, the fallback generator (the
// case-based one for code and tree, the offline instruction reader for language) answers instead, and the
// proposal says why.
#include <mend/generate/prompt.hpp>
#include <mend/llm/chat.hpp>

#include <optional>

namespace mend::generate {

struct LlmOptions {
  int repair_rounds = 2;                       // requests after the first, each fed the last answer's problems
  std::optional<double> temperature = 0.0;     // 0: the same prompt gives the same answer where the server can
  std::optional<long long> seed;
  std::optional<long long> max_tokens = 2048;  // a recovery is short; a longer answer is cut and repaired
  std::size_t max_htn_lines = PromptOptions{}.max_htn_lines;
};

class LlmGenerator final : public Generator {
 public:
  // `client` and `fallback` must outlive the generator; `fallback` may be null (no fallback).
  LlmGenerator(LlmFormat format, const llm::Client& client, LlmOptions options = {},
               const Generator* fallback = nullptr);
  [[nodiscard]] Source source() const override { return source_of(format_); }
  // Errors only as check_request gives them, and for a language request without an instruction.
  [[nodiscard]] std::expected<Proposal, model::Error> generate(const Request& request) const override;

 private:
  LlmFormat format_;
  const llm::Client& client_;
  LlmOptions options_;
  const Generator* fallback_;
};

}  // namespace mend::generate
