#pragma once
// Tasks named in an instruction: by id ("K_fasten_seat") or in words ("fastening the seat", "the harness
// routing", "the front left wheel"), ranked by how many of the task id's words the phrase has.
#include "instruction_words.hpp"

#include <mend/model/cell.hpp>

#include <optional>
#include <vector>

namespace mend::generate::detail {

struct TaskFit {
  model::NodeId task;
  double score = 0;  // in (0, 1]: the share of words the phrase and the id have in common
};

// The cell's atomic task whose id is the token (any case).
[[nodiscard]] std::optional<model::NodeId> task_by_id(const model::Cell& cell, const Token& token);
// The atomic tasks the phrase's words fit, best first (equal scores in cell order); a task fits when it shares
// at least one word. Words compare by stem (routing = route); a two-letter id word is read as initials
// ("fl" = front left; "front" alone counts half).
[[nodiscard]] std::vector<TaskFit> rank_tasks(const model::Cell& cell, const Tokens& phrase);
// How many of the ranked tasks share the best score.
[[nodiscard]] std::size_t tied_best(const std::vector<TaskFit>& ranked);

}  // namespace mend::generate::detail
