// Running out of memory after the input was read: one clear message naming the step and the file, the fix,
// exit 2 and no output file, never "internal error: std::bad_alloc" or a core dump. The child runs under an
// address-space cap (`ulimit -v`) that the command's reading fits in and its work does not; a sanitizer build
// runs without caps (AddressSanitizer's shadow memory alone is larger), so these tests are skipped there.
#include "capped_run.hpp"
#include "cli_support.hpp"

namespace {
using namespace mend::test;

bool only_the_outputs_absent(const std::filesystem::path& dir) {
  for (const auto& name : files_below(dir))
    if (name != "stderr.txt") return false;
  return true;
}

constexpr std::size_t cap_kib = 80'000;  // atv.yaml is read and planned in it; 1000 copies of it are not

TEST(CliOutOfMemory, SchedulePlanningPastTheCapNamesTheCellAndTheFix) {
#ifdef MEND_SANITIZED
  GTEST_SKIP() << "no address-space cap under AddressSanitizer";
#endif
  TempDir tmp;
  const std::string atv = "'" + example("atv.yaml") + "'";
  CappedRun fits = run_capped(tmp.path, cap_kib, "schedule " + atv + " --time-limit 1");
  ASSERT_EQ(fits.exit_code, 0) << "the cap leaves room for reading and planning the cell itself: " << fits.err;

  CappedRun r = run_capped(tmp.path, cap_kib, "schedule " + atv + " --products 1000 --time-limit 1 -o s.json --csv s.csv");
  EXPECT_FALSE(r.signalled) << r.err;
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "mend: out of memory while planning '" + example("atv.yaml") + "' for 1000 products"))
      << r.err;
  EXPECT_TRUE(contains(r.err, "give mend less input")) << r.err;
  EXPECT_TRUE(contains(r.err, "or more memory")) << r.err;
  EXPECT_FALSE(contains(r.err, "internal error")) << r.err;
  EXPECT_TRUE(only_the_outputs_absent(tmp.path)) << "no output, no temporary file";
}

TEST(CliOutOfMemory, ExportModelPastTheCapNamesTheOutput) {
#ifdef MEND_SANITIZED
  GTEST_SKIP() << "no address-space cap under AddressSanitizer";
#endif
  TempDir tmp;
  const std::string atv = "'" + example("atv.yaml") + "'";
  CappedRun r = run_capped(tmp.path, cap_kib, "export-model " + atv + " --products 1000 -o model.mzn");
  EXPECT_FALSE(r.signalled) << r.err;
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "mend: out of memory while writing 'model.mzn', the model of '" + example("atv.yaml")))
      << r.err;
  EXPECT_FALSE(contains(r.err, "internal error")) << r.err;
  EXPECT_TRUE(only_the_outputs_absent(tmp.path)) << "no output, no temporary file";
}

}  // namespace
