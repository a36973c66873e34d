// libFuzzer target: the authors' three-file reader. The input is split at lines `---8<---` into the HTN, the
// task model and the problem description (missing parts are empty files); a cell that loads must round-trip
// through the native format.
#include "fuzz_io.hpp"

#include <array>

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  std::string_view rest(reinterpret_cast<const char*>(data), size);
  constexpr std::string_view cut = "\n---8<---\n";
  std::array<std::string_view, 3> parts;
  for (auto& part : parts) {
    const std::size_t at = rest.find(cut);
    part = rest.substr(0, at);
    rest = at == std::string_view::npos ? std::string_view{} : rest.substr(at + cut.size());
  }
  using mend::fuzz::put;
  auto loaded = mend::io::load_authors_cell(put("htn.yaml", parts[0]), put("task_model.yaml", parts[1]),
                                            put("problem_description.yaml", parts[2]));
  if (loaded) mend::fuzz::native_round_trip(loaded->cell, mend::io::Syntax::yaml);
  return 0;
}
