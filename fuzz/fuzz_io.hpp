#pragma once
// Shared by the io fuzz targets. Cell readers take paths, so an input is written to a file in this process's
// own scratch folder first; the state, schedule and contingency readers read against the project's ATV
// example cell (examples/cells/atv.yaml).
#include "fuzz_require.hpp"

#include <mend/io/cell_io.hpp>
#include <mend/io/schedule_io.hpp>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace mend::fuzz {

inline const std::filesystem::path& scratch() {
  static const std::filesystem::path dir = [] {
    auto path = std::filesystem::temp_directory_path() / ("mend-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(path);
    std::atexit([] { std::filesystem::remove_all(scratch()); });
    return path;
  }();
  return dir;
}

inline std::filesystem::path put(const std::string& name, std::string_view bytes) {
  const auto path = scratch() / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  require(static_cast<bool>(out.flush()), "cannot write the scratch file");
  return path;
}

inline const model::Cell& atv_cell() {
  static const model::Cell cell = [] {
    auto loaded = io::load_cell(MEND_SOURCE_DIR "/examples/cells/atv.yaml");
    require(loaded.has_value(), "examples/cells/atv.yaml does not load");
    return loaded->cell;
  }();
  return cell;
}

// What mend writes, mend reads: a cell that loads is written natively, and that file loads and writes the same.
inline void native_round_trip(const model::Cell& cell, io::Syntax syntax) {
  const auto written = io::write_native(cell, syntax);
  require(written.has_value(), "a cell that loads cannot be written");
  const std::string& text = *written;
  auto back = io::load_cell(put(syntax == io::Syntax::json ? "again.json" : "again.yaml", text));
  require(back.has_value(), "a cell mend wrote does not load back");
  require(io::write_native(back->cell, syntax) == text, "a cell mend wrote loads back different");
}

// The schedule reader on a file named fuzz.<suffix>; a schedule that reads must write in that format and read
// back to the same text.
inline void schedule_round_trip(std::string_view text, const std::string& suffix) {
  const auto& cell = atv_cell();
  auto loaded = io::parse_schedule(text, "fuzz." + suffix, cell);
  if (!loaded) return;
  auto write = [&](const schedule::Schedule& s) {
    return suffix == "csv" ? io::write_schedule_csv(cell, s) : io::write_schedule_json(cell, s);
  };
  const std::string written = write(loaded->schedule);
  auto back = io::parse_schedule(written, "again." + suffix, cell);
  require(back.has_value(), "a schedule mend wrote does not read back");
  require(write(back->schedule) == written, "a schedule mend wrote reads back different");
}

}  // namespace mend::fuzz
