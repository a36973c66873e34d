#include <mend/model/attempt.hpp>

#include <array>

namespace mend::model {
namespace {
constexpr std::array<std::string_view, 6> outcome_names{"valid",     "invalid", "unparsable",
                                                         "truncated", "failed",  "no-candidate"};
}  // namespace

std::string_view to_string(AttemptOutcome o) { return outcome_names.at(static_cast<std::size_t>(o)); }

std::optional<AttemptOutcome> parse_attempt_outcome(std::string_view text) {
  for (std::size_t i = 0; i < outcome_names.size(); ++i)
    if (outcome_names[i] == text) return static_cast<AttemptOutcome>(i);
  return std::nullopt;
}

}  // namespace mend::model
