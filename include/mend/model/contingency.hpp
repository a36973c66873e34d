#pragma once
// A contingency: what went wrong and where, as the cell monitor reports it (docs/contingency.md). Read from
// contingency files (io) and from procedure headers (procedure); the contingency manager acts on it.
#include <optional>
#include <string>
#include <string_view>

namespace mend::model {

enum class Category { agent, task, motion, part, misc };
[[nodiscard]] std::string_view to_string(Category);
// Accepts the five names and "miscellaneous".
[[nodiscard]] std::optional<Category> parse_category(std::string_view);

struct Contingency {
  std::string name;  // e.g. "screw not found"
  std::optional<Category> category;
  std::string failed;  // the id of the task or subtree where it was detected
  std::string agent;
  std::string part;
  std::string description;
  bool operator==(const Contingency&) const = default;
  [[nodiscard]] bool empty() const { return *this == Contingency{}; }
};

}  // namespace mend::model
