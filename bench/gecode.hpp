#pragma once
// MiniZinc + Gecode on the model `mend export-model --format minizinc` writes, for the benchmarks'
// comparison columns. Debian's gecode.msc points at an outdated library folder, so a solver
// configuration using the presolver library is written beside the model.
#include <mend/export/model_export.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace mend::bench {

struct GecodeResult {
  long makespan = -1;  // best makespan within the limit; -1: none
  bool proven = false;
};

inline bool have_minizinc() { return std::system("minizinc --version > /dev/null 2>&1") == 0; }

inline GecodeResult gecode_makespan(const model::Cell& cell, int limit_s) {
  auto exported = exporter::export_model(cell, exporter::ModelFormat::minizinc);
  if (!exported) return {};
  const auto dir = std::filesystem::temp_directory_path() / ("mend-bench-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "solvers");
  std::ofstream(dir / "solvers" / "bench-gecode.msc")
      << R"({"id": "org.mend.bench.gecode", "name": "Gecode", "version": "6.2.0", )"
      << R"("mznlib": "/usr/share/minizinc/gecode_presolver", "executable": "/usr/bin/fzn-gecode", )"
      << R"("tags": ["cp", "int"], "stdFlags": ["-a", "-f", "-n", "-p", "-r", "-s", "-t"], )"
      << R"("supportsMzn": false, "supportsFzn": true, "needsSolns2Out": true})";
  std::ofstream(dir / "model.mzn") << exported->text;
  const auto out = dir / "out.txt";
  const std::string command = "MZN_SOLVER_PATH='" + (dir / "solvers").string() + "' timeout " +
                              std::to_string(limit_s + 30) + " minizinc --solver org.mend.bench.gecode -a --time-limit " +
                              std::to_string(limit_s * 1000) + " '" + (dir / "model.mzn").string() + "' > '" +
                              out.string() + "' 2>&1";
  const int rc = std::system(command.c_str());
  GecodeResult result;
  std::ifstream in(out);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("makespan = ", 0) == 0) result.makespan = std::atol(line.c_str() + 11);
    if (line == "==========") result.proven = true;
  }
  std::filesystem::remove_all(dir);
  if (rc != 0 && result.makespan < 0) return {};
  return result;
}

}  // namespace mend::bench
