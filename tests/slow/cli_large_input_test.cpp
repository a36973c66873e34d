// A 10 MB YAML document of real data (280 000 small maps) through `mend validate`: heavy for the YAML reader
// (seconds and about 1 GB), so it runs with the slow suite. It must end in a clear refusal, not a crash.
#include "test_support.hpp"

#include <chrono>

namespace {
using namespace mend::test;

TEST(CliLargeInput, TenMegabytesOfDataThatIsNotACell) {
  std::string data;
  data.reserve((10u << 20) + 64);
  while (data.size() < (10u << 20)) data += "- {id: agent_" + std::to_string(data.size()) + ", kind: robot}\n";
  TempDir tmp;
  auto path = tmp.file("ten_megabytes_of_data.yaml", data);
  const auto start = std::chrono::steady_clock::now();
  RunResult r = run_mend({"validate", path.string()});
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.exit_code, 2) << r.err.substr(0, 2000);
  EXPECT_NE(r.err.find("ten_megabytes_of_data.yaml"), std::string::npos) << r.err.substr(0, 2000);
  EXPECT_NE(r.err.find("not a cell"), std::string::npos) << r.err.substr(0, 2000);
  RecordProperty("seconds", std::to_string(seconds));  // for the record only: tests assert results, not time
}

}  // namespace
