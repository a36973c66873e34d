#pragma once
// The prompts of the LLM generators (docs/generation.md, "LLM generators"), our own text built from a request:
// the three primitives and what they do, the cell's agents with the verbs of the tasks each can do and the cell's
// rules (who may move parts), the part of the HTN the procedure concerns (the failed node's ancestors, one line
// each; the planning node's subtree with the failed node's in full and its siblings folded; the contingency
// agent's other pending tasks), the contingency, the k retrieved examples, and last what to answer: an empty
// function named after the contingency (code), the same after the expert's instruction (language), or a
// dictionary of nodes (tree, the paper's baseline). The cell-specific constraint for the answer comes with it:
// GBNF and ops JSON Schema for code and language, the tree JSON Schema for the tree.
#include <mend/generate/generator.hpp>
#include <mend/llm/chat.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mend::generate {

// What the model is asked to write.
enum class LlmFormat {
  code,      // code-to-code: complete an empty `def recovery_...():` from the examples
  language,  // language-to-code: turn the expert's instruction into that function
  tree,      // the baseline: the procedure as a nested dictionary of nodes
};
// The source of what a model writes in that format: llm_code, llm_language, llm_tree.
[[nodiscard]] Source source_of(LlmFormat);
[[nodiscard]] std::optional<LlmFormat> parse_llm_format(std::string_view);  // "code" | "language" | "tree"

struct Prompt {
  std::vector<llm::Message> messages;  // system, then user
  std::string function_name;           // the function (or the dictionary's procedure) the answer must hold
  std::string grammar;                 // cell-specific GBNF of the answer (code and language), else empty
  // Cell-specific JSON Schema of the answer: of the ops syntax (code and language), of the tree (tree).
  std::string json_schema;
  // Characters of every message's content: what is compared with the authors' ~30 000-character prompt.
  [[nodiscard]] std::size_t characters() const;
  // Every message under a "[role]" line: the text an attempt stores as its prompt.
  [[nodiscard]] std::string text() const;
};

struct PromptOptions {
  // The server is held to the ops JSON schema (the constraint sent is json-schema), so the answer is asked
  // for as an ops JSON object instead of code.
  bool ops_answer = false;
  std::size_t max_htn_lines = 80;  // the task network is cut (and says so) past this many node lines
};

// The prompt for a request (check_request must have passed). Examples that do not parse are left out, and
// the prompt says how many were given.
[[nodiscard]] Prompt build_prompt(const Request& request, LlmFormat format, const PromptOptions& options = {});

// The user message of a repair round: the problems found in the previous answer (one per line, as the
// extractor and the validator worded them) and the request to send the whole corrected answer.
[[nodiscard]] std::string repair_message(std::string_view problems, const Prompt& prompt, LlmFormat format,
                                         bool ops_answer);

}  // namespace mend::generate
