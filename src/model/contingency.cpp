#include <mend/model/contingency.hpp>

#include <array>

namespace mend::model {
namespace {
constexpr std::array<std::string_view, 5> category_names{"agent", "task", "motion", "part", "misc"};
}  // namespace

std::string_view to_string(Category c) { return category_names.at(static_cast<std::size_t>(c)); }

std::optional<Category> parse_category(std::string_view text) {
  if (text == "miscellaneous") return Category::misc;
  for (std::size_t i = 0; i < category_names.size(); ++i)
    if (category_names[i] == text) return static_cast<Category>(i);
  return std::nullopt;
}

}  // namespace mend::model
