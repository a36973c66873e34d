// libFuzzer target: the native cell reader on arbitrary bytes as a .json file, then the round trip on what loads.
#include "fuzz_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  auto loaded = mend::io::load_cell(mend::fuzz::put("cell.json", bytes));
  if (loaded) mend::fuzz::native_round_trip(loaded->cell, mend::io::Syntax::json);
  return 0;
}
