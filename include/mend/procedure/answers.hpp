#pragma once
// A file of raw LLM answers checked as a whole against one cell: every procedure the extractor finds (the forms
// models write, extract.hpp), validated one by one, and the findings counted by kind. It is how mend measures
// a set of answers it did not ask for, such as a model's answers kept by someone else (docs/eval.md, "Answers
// written for another system").
#include <mend/model/cell.hpp>
#include <mend/procedure/extract.hpp>
#include <mend/procedure/validate.hpp>

#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace mend::procedure {

struct AnswerCheck {
  Extraction extraction;
  std::vector<model::Diagnostics> found;  // per procedure of extraction.procedures, in order
  std::size_t valid = 0;                  // procedures without an error
  // Error findings by diagnostic code, each finding counted, and the procedures with at least one of that code.
  std::map<std::string, std::size_t> errors, procedures_with;
  std::map<std::string, std::size_t> warnings;  // warning findings by code, each counted
  // The extractor's repairs and skipped pieces by kind: the note or reason with its line numbers, names and
  // other figures left out ("a second procedure named `_` (lines N-N) was renamed `_`").
  std::map<std::string, std::size_t> repairs, skipped;
};

// Extracts every procedure in `text` and validates each against `cell` (no state: nothing is done yet).
[[nodiscard]] AnswerCheck check_answers(std::string_view text, const std::string& file, const model::Cell& cell,
                                        const ValidateOptions& options = {});

// A note's or a reason's kind, as AnswerCheck counts them.
[[nodiscard]] std::string note_kind(std::string_view note);

}  // namespace mend::procedure
