#pragma once
// Shared by every fuzz target: an oracle that fails stops the run with an abort libFuzzer reports as a crash.
#include <cstdio>
#include <cstdlib>

namespace mend::fuzz {

inline void require(bool ok, const char* what) {
  if (ok) return;
  std::fprintf(stderr, "fuzz oracle failed: %s\n", what);
  std::abort();
}

}  // namespace mend::fuzz
