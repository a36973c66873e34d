#include <mend/model/id_text.hpp>
#include <mend/model/text_input.hpp>

#include <cstdio>

namespace mend::model {

std::optional<std::string> id_problem(std::string_view id) {
  if (id.empty()) return "is empty";
  if (id.size() > max_id_bytes)
    return "is " + std::to_string(id.size()) + " bytes long, more than the limit of " + std::to_string(max_id_bytes);
  if (const std::size_t bad = first_invalid_utf8(id); bad != std::string_view::npos)
    return "is not UTF-8 text (at byte " + std::to_string(bad) + ")";
  if (const auto control = first_control_character(id)) {
    char hex[8];
    std::snprintf(hex, sizeof hex, "%04X", control->code);
    return "holds the control character U+" + std::string(hex) + " at byte " + std::to_string(control->offset);
  }
  return std::nullopt;
}

std::vector<IdWord> id_words(std::string_view id) {
  std::vector<IdWord> words;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= id.size(); ++i) {
    if (i < id.size() && id[i] != '_' && id[i] != '-' && id[i] != '.' && id[i] != ' ') continue;
    if (i > start) words.push_back({id.substr(start, i - start), start});
    start = i + 1;
  }
  return words;
}

}  // namespace mend::model
