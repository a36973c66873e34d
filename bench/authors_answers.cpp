// The paper authors' own LLM answers checked by mend: every procedure in a file of raw answers (as their
// repository keeps them: functions glued to each other, prose, fences, calls after the functions) is extracted
// by mend's extractor as it stands, validated against the authors' ATV cell (atv_paper, and atv_case_study, the
// same cell with the helpers their case study added; both read as the authors' solver reads them), and the
// findings counted by kind. The answers are not part of this project: give the file.
// Usage: bench_authors_answers FILE [--examples]
//   --examples  one finding of each kind (errors and warnings), with its procedure
#include <mend/io/cell_io.hpp>
#include <mend/procedure/answers.hpp>
#include <mend/procedure/source.hpp>

#include <cstring>
#include <filesystem>
#include <iostream>

namespace {

using namespace mend;

void report(const std::string& file, const std::string& cell_file, const std::string& text, const model::Cell& cell,
            bool examples) {
  // The authors' planning node was an empty node their tool added; the HTN root stands for it here.
  const procedure::ValidateOptions options{.allow_missing_durations = true};
  const auto check = procedure::check_answers(text, file, cell, options);
  const auto& procedures = check.extraction.procedures;
  std::size_t operations = 0;
  for (const auto& p : procedures) operations += p.operations.size();
  std::cout << file << " on " << cell_file << " (" << cell.agents.size() << " agents, planning node "
            << cell.node(cell.root).name << "):\n"
            << "  procedures extracted: " << procedures.size() << " (" << operations << " operations)\n"
            << "  valid: " << check.valid << ", with errors: " << procedures.size() - check.valid << "\n";
  std::cout << "  errors by kind (findings, procedures):\n";
  for (const auto& [code, n] : check.errors)
    std::cout << "    " << code << ": " << n << " in " << check.procedures_with.at(code) << "\n";
  std::cout << "  warnings by kind (findings):\n";
  for (const auto& [code, n] : check.warnings) std::cout << "    " << code << ": " << n << "\n";
  std::cout << "  extractor repairs:\n";
  for (const auto& [kind, n] : check.repairs) std::cout << "    " << n << " x " << kind << "\n";
  std::cout << "  skipped pieces:\n";
  for (const auto& [kind, n] : check.skipped) std::cout << "    " << n << " x " << kind << "\n";
  if (!examples) return;
  std::cout << "  one finding of each kind:\n";
  std::map<std::string, bool> shown;
  for (std::size_t i = 0; i < procedures.size(); ++i)
    for (const auto& d : check.found[i].items)
      if (!shown[d.code]) {
        shown[d.code] = true;
        std::cout << "    " << procedures[i].name << ": " << d.str() << "\n";
      }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::strncmp(argv[1], "--", 2) == 0) {
    std::cerr << "usage: bench_authors_answers FILE [--examples]\n";
    return 2;
  }
  const std::string file = argv[1];
  const bool examples = argc > 2 && std::strcmp(argv[2], "--examples") == 0;
  const std::filesystem::path lockheed = std::filesystem::path(MEND_SHARED_DIR) / "lockheed";
  if (!std::filesystem::is_directory(lockheed)) {
    std::cout << "skipped: the authors' data (" << lockheed.string() << ") is absent\n";
    return 0;
  }
  if (!std::filesystem::exists(file)) {
    std::cout << "skipped: the answers file " << file << " is absent\n";
    return 0;
  }
  auto text = procedure::read_source_text(file);
  if (!text) {
    std::cerr << text.error().str() << "\n";
    return 1;
  }
  // The paper's cell, and the same cell as the authors' case study left it (with the helper H2 and X added).
  for (const char* problem_file : {"atv_paper/problem_description_ATV.yaml",
                                   "atv_case_study/current_problem_description_ATV.yaml"}) {
    const std::filesystem::path problem = lockheed / problem_file;
    if (!std::filesystem::exists(problem)) {
      std::cout << "skipped: " << problem.string() << " is absent\n";
      continue;
    }
    auto cell = io::load_cell(problem, {.compat = io::Compat::authors});
    if (!cell) {
      std::cerr << problem.string() << ": " << cell.error().str() << "\n";
      return 1;
    }
    report(file, problem_file, *text, cell->cell, examples);
  }
  return 0;
}
