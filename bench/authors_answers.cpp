// The paper authors' own LLM answers checked by mend: every procedure in a file of raw answers (as their
// repository keeps them: functions glued to each other, prose, fences, calls after the functions) is extracted
// by mend's extractor as it stands, validated against the authors' ATV cell (atv_paper, read as the authors'
// solver reads it), and the findings counted by kind. The answers are not part of this project: give the file.
// Usage: bench_authors_answers FILE [--examples]
//   --examples  one finding of each kind, with its procedure
#include <mend/io/cell_io.hpp>
#include <mend/procedure/answers.hpp>
#include <mend/procedure/source.hpp>

#include <cstring>
#include <filesystem>
#include <iostream>

int main(int argc, char** argv) {
  using namespace mend;
  if (argc < 2 || std::strncmp(argv[1], "--", 2) == 0) {
    std::cerr << "usage: bench_authors_answers FILE [--examples]\n";
    return 2;
  }
  const std::string file = argv[1];
  const bool examples = argc > 2 && std::strcmp(argv[2], "--examples") == 0;
  const std::filesystem::path problem =
      std::filesystem::path(MEND_SHARED_DIR) / "lockheed" / "atv_paper" / "problem_description_ATV.yaml";
  if (!std::filesystem::exists(problem)) {
    std::cout << "skipped: the authors' ATV cell (" << problem.string() << ") is absent\n";
    return 0;
  }
  if (!std::filesystem::exists(file)) {
    std::cout << "skipped: the answers file " << file << " is absent\n";
    return 0;
  }
  auto cell = io::load_cell(problem, {.compat = io::Compat::authors});
  if (!cell) {
    std::cerr << problem.string() << ": " << cell.error().str() << "\n";
    return 1;
  }
  auto text = procedure::read_source_text(file);
  if (!text) {
    std::cerr << text.error().str() << "\n";
    return 1;
  }
  // The authors' planning node was an empty node their tool added; the HTN root stands for it here.
  const procedure::ValidateOptions options{.allow_missing_durations = true};
  const auto check = procedure::check_answers(*text, file, cell->cell, options);
  const auto& procedures = check.extraction.procedures;
  std::size_t operations = 0;
  for (const auto& p : procedures) operations += p.operations.size();
  std::cout << file << " on " << cell->cell.name << " (" << cell->cell.agents.size() << " agents, planning node "
            << cell->cell.node(cell->cell.root).name << "):\n"
            << "  procedures extracted: " << procedures.size() << " (" << operations << " operations)\n"
            << "  valid: " << check.valid << ", with errors: " << procedures.size() - check.valid << "\n";
  std::cout << "  errors by kind (findings, procedures):\n";
  for (const auto& [code, n] : check.errors)
    std::cout << "    " << code << ": " << n << " in " << check.procedures_with.at(code) << "\n";
  std::cout << "  extractor repairs:\n";
  for (const auto& [kind, n] : check.repairs) std::cout << "    " << n << " x " << kind << "\n";
  std::cout << "  skipped pieces:\n";
  for (const auto& [kind, n] : check.skipped) std::cout << "    " << n << " x " << kind << "\n";
  if (examples) {
    std::cout << "  one finding of each kind:\n";
    std::map<std::string, bool> shown;
    for (std::size_t i = 0; i < procedures.size(); ++i)
      for (const auto& d : check.found[i].items)
        if (d.severity == model::Severity::error && !shown[d.code]) {
          shown[d.code] = true;
          std::cout << "    " << procedures[i].name << ": " << d.str() << "\n";
        }
  }
  return 0;
}
