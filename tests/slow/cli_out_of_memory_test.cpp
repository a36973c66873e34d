// `convert` running out of memory while writing: the YAML writer's std::bad_alloc aborted mend with a core
// dump. A 60 000-node cell (4 MB) is read and validated under a 120 MB address-space cap, and converted under
// it: the message names the output and the input, the fix, exit 2, and nothing is written (no file, no
// temporary, no folder). One malloc arena (MALLOC_ARENA_MAX=1) keeps the address space a thread takes from
// depending on the machine. Seconds per run on a loaded machine, so in the slow suite.
#include "capped_run.hpp"

#include <fstream>

namespace {
using namespace mend::test;

// A parallel root over sequential groups of ten tasks, each doable by two of eight robots.
void write_cell(const std::filesystem::path& path, std::size_t nodes) {
  std::ofstream out(path);
  out << "mend: 1\nname: large\nagents:\n";
  for (int r = 0; r < 8; ++r) out << "  - {id: r" << r << ", kind: robot}\n";
  out << "htn:\n  id: root\n  type: parallel\n  children:\n";
  for (std::size_t g = 0; g < (nodes - 1) / 11; ++g) {
    out << "    - id: sub" << g << "\n      type: sequential\n      children:\n";
    for (std::size_t t = 0; t < 10; ++t)
      out << "        - {id: sub" << g << "_task" << t << ", type: atomic, agents: {r" << (g + t) % 8 << ": "
          << 2 + t % 5 << ", r" << (g + t + 3) % 8 << ": " << 3 + t % 4 << "}}\n";
  }
}

constexpr std::size_t cap_kib = 120'000;
const std::string one_arena = "MALLOC_ARENA_MAX=1";

TEST(CliOutOfMemory, ConvertWritingPastTheCapNamesTheOutputAndWritesNothing) {
#ifdef MEND_SANITIZED
  GTEST_SKIP() << "no address-space cap under AddressSanitizer";
#endif
  TempDir tmp;
  const auto work = tmp.path / "work";
  std::filesystem::create_directories(work);
  write_cell(tmp.path / "large.yaml", 60'000);
  CappedRun read = run_capped(work, cap_kib, "validate ../large.yaml", one_arena);
  ASSERT_EQ(read.exit_code, 0) << "the cap leaves room to read the cell: " << read.err;

  for (const std::string& args : {std::string("convert ../large.yaml -o large.yaml"),
                                  std::string("convert ../large.yaml --format authors -o authors")}) {
    CappedRun r = run_capped(work, cap_kib, args, one_arena);
    EXPECT_FALSE(r.signalled) << args << ": " << r.err;
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    const std::string out = args.ends_with("authors") ? "authors" : "large.yaml";
    EXPECT_NE(r.err.find("mend: out of memory while writing '" + out + "' from '../large.yaml'"), std::string::npos)
        << args << ": " << r.err;
    EXPECT_NE(r.err.find("give mend less input"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
    EXPECT_EQ(files_below(work), std::vector<std::string>{"stderr.txt"}) << args << ": nothing written";
    EXPECT_FALSE(std::filesystem::exists(work / "authors")) << "no folder either";
  }
}

}  // namespace
