#pragma once
// Reading a schedule's status word, in one place for every reader (schedule files, the run log): the words
// are those schedule::to_string writes.
#include <mend/schedule/schedule.hpp>

#include <optional>
#include <string>
#include <string_view>

namespace mend::schedule {

[[nodiscard]] std::optional<Status> parse_status(std::string_view text);
[[nodiscard]] std::string status_names();  // "optimal, feasible, infeasible, none", for messages

}  // namespace mend::schedule
