// libFuzzer target: the code parser on arbitrary bytes, then the round-trip oracle on what it accepts.
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto parsed = mend::procedure::parse_code(text);
  if (parsed) mend::fuzz::round_trip(*parsed);
  return 0;
}
