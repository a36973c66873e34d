// libFuzzer target: the execution-state reader (YAML, or JSON when the input starts with `{`) against the ATV
// example cell; a state that reads must write and read back to the same text.
#include "fuzz_io.hpp"

#include <mend/io/state_io.hpp>

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto syntax = text.starts_with('{') ? mend::io::Syntax::json : mend::io::Syntax::yaml;
  const auto& cell = mend::fuzz::atv_cell();
  auto state = mend::io::parse_state(text, syntax, cell);
  if (!state) return 0;
  const std::string written = mend::io::write_state(cell, *state, syntax);
  auto back = mend::io::parse_state(written, syntax, cell);
  mend::fuzz::require(back.has_value(), "a state mend wrote does not read back");
  mend::fuzz::require(mend::io::write_state(cell, *back, syntax) == written, "a state mend wrote reads back different");
  return 0;
}
