// libFuzzer target: the LLM-answer extractor on arbitrary bytes; whatever it returns must round-trip.
#include "fuzz_common.hpp"

#include <mend/procedure/extract.hpp>

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto found = mend::procedure::extract(text);
  mend::fuzz::require(found.procedures.size() == found.sources.size(), "one source per procedure");
  if (!found.procedures.empty()) mend::fuzz::round_trip(found.procedures);
  return 0;
}
