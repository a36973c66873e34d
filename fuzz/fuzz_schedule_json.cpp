// libFuzzer target: the schedule reader on arbitrary bytes as a .json file, with the round trip (fuzz_io.hpp).
#include "fuzz_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  mend::fuzz::schedule_round_trip(std::string_view(reinterpret_cast<const char*>(data), size), "json");
  return 0;
}
