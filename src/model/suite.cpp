#include <mend/model/suite.hpp>

#include <array>
#include <utility>

namespace mend::model {
namespace {

constexpr std::array<std::pair<StepKind, std::string_view>, 21> step_names{{
    {StepKind::set_unavailable, "set_unavailable"},
    {StepKind::reassign, "reassign"},
    {StepKind::retreat, "retreat"},
    {StepKind::home, "home"},
    {StepKind::reattempt, "reattempt"},
    {StepKind::wait, "wait"},
    {StepKind::inspect, "inspect"},
    {StepKind::remove, "remove"},
    {StepKind::replace, "replace"},
    {StepKind::repair, "repair"},
    {StepKind::finish, "finish"},
    {StepKind::fasten, "fasten"},
    {StepKind::connect, "connect"},
    {StepKind::fill, "fill"},
    {StepKind::adjust, "adjust"},
    {StepKind::clean, "clean"},
    {StepKind::fetch, "fetch"},
    {StepKind::move_aside, "move_aside"},
    {StepKind::enter_data, "enter_data"},
    {StepKind::discard, "discard"},
    {StepKind::human, "human"},
}};

}  // namespace

std::string_view to_string(StepKind kind) {
  for (const auto& [k, name] : step_names)
    if (k == kind) return name;
  return "?";
}

std::optional<StepKind> parse_step_kind(std::string_view text) {
  for (const auto& [k, name] : step_names)
    if (name == text) return k;
  return std::nullopt;
}

std::string step_kind_names() {
  std::string out;
  for (const auto& [k, name] : step_names) out += (out.empty() ? "" : ", ") + std::string(name);
  return out;
}

}  // namespace mend::model
