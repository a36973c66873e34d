#pragma once
// Typed indices: an id is a position in one of the cell's vectors, and the tag keeps
// agents, nodes and parts from being mixed up at compile time.
#include <compare>
#include <cstdint>
#include <functional>
#include <limits>

namespace mend::model {

template <class Tag>
struct Id {
  static constexpr std::uint32_t invalid_value = std::numeric_limits<std::uint32_t>::max();
  std::uint32_t value = invalid_value;

  constexpr Id() = default;
  constexpr explicit Id(std::uint32_t v) : value(v) {}
  constexpr explicit Id(std::size_t v) : value(static_cast<std::uint32_t>(v)) {}
  constexpr explicit Id(int v) : value(static_cast<std::uint32_t>(v)) {}
  [[nodiscard]] constexpr bool valid() const { return value != invalid_value; }
  [[nodiscard]] constexpr std::size_t index() const { return value; }
  constexpr auto operator<=>(const Id&) const = default;
};

using AgentId = Id<struct AgentTag>;
using NodeId = Id<struct NodeTag>;
using PartId = Id<struct PartTag>;

}  // namespace mend::model

template <class Tag>
struct std::hash<mend::model::Id<Tag>> {
  std::size_t operator()(const mend::model::Id<Tag>& id) const noexcept {
    return std::hash<std::uint32_t>{}(id.value);
  }
};
