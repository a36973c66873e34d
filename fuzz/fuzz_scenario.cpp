// libFuzzer target: the scenario-file reader (YAML) against the ATV example cell.
#include "fuzz_io.hpp"

#include <mend/io/scenario_io.hpp>

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto document = mend::io::parse_document(text, mend::io::Syntax::yaml, "scenario.yaml");
  if (document) (void)mend::io::scenario_from_document(*document, mend::fuzz::atv_cell(), "scenario.yaml");
  return 0;
}
