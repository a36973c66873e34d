#pragma once
// Finds procedures in a raw LLM answer: prose around them, Markdown fences, several functions in one answer,
// a `def` glued to the end of the previous line, calls after the function (`recovery_x()`,
// `toolset.export_new_htn()`), JSON blocks in ops or tree form; and the forms models write beyond the procedure
// language, each repaired with a note: toolset calls with no `def` (one procedure named after its first added
// node), a `return` ending a function (also with a `def` glued to it), two functions of one name (the second
// renamed `name_2`), parameters bound from the contingency (`def r3_down(agent):`; `context` supplies fields the
// answer's own `# contingency.` lines do not). Returns what it found and every piece it skipped, with the reason,
// so a repair prompt can say exactly what was wrong. Nothing is executed.
#include <mend/procedure/procedure.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace mend::procedure {

struct Skipped {
  int first_line = 0;  // 1-based, inclusive
  int last_line = 0;
  std::string reason;   // "prose", "trailing call outside a function", "could not parse: ..."
  std::string excerpt;  // the first skipped line, shortened
};

struct Extraction {
  std::vector<Procedure> procedures;
  std::vector<std::string> sources;  // the text each procedure was parsed from
  std::vector<Skipped> skipped;
  std::vector<std::string> notes;    // repairs made, e.g. "line 7: a function glued to the previous line"
};

Extraction extract(std::string_view answer, const std::string& file = {}, const model::Contingency& context = {});

}  // namespace mend::procedure
