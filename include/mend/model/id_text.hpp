#pragma once
// Ids as text, in one place: what an id (of a node, agent, part or station) may contain, and the words a
// task id is made of ("stationG_fasten_upper_cover1" -> stationG, fasten, upper, cover1).
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mend::model {

// Ids are what every file, schedule, CSV line, message and Gantt label names a thing by, so they must survive
// every format mend reads and writes: not empty, valid UTF-8, no control characters (U+0000-U+001F, U+007F,
// U+0080-U+009F: NUL, tabs and line breaks among them), at most this many bytes (real ids are under 80).
inline constexpr std::size_t max_id_bytes = 256;

// What is wrong with `id` ("is empty", "holds the control character U+000A at byte 3", ...), or nullopt.
[[nodiscard]] std::optional<std::string> id_problem(std::string_view id);

// One word of a task id: the text between separators ('_', '-', '.', ' ') and where it starts.
struct IdWord {
  std::string_view text;
  std::size_t offset = 0;
};
[[nodiscard]] std::vector<IdWord> id_words(std::string_view id);

}  // namespace mend::model
