#pragma once
// Seeds derived from a seed and a text (FNV-1a), so that a random draw depends only on what it is for and not
// on how many draws came before: a resumed run's reviewer, or one scenario of a suite among others.
#include <cstdint>
#include <string_view>

namespace mend::model {

[[nodiscard]] constexpr std::uint64_t text_seed(std::uint64_t seed, std::string_view text) {
  std::uint64_t h = 14695981039346656037ULL ^ seed;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ULL;
  return h;
}

}  // namespace mend::model
