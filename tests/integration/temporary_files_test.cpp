// What a command leaves behind when it is ended while it works: an output killed (kill -9) while being
// written leaves no hidden temporary beside it, and `mend eval` ended by SIGTERM, SIGHUP or a second Ctrl-C
// leaves no scratch folder.
#include "run_support.hpp"

#include <signal.h>

#include <chrono>
#include <thread>

using namespace mend::test;

namespace {

// Whether the process has ended, leaving it to wait_for.
bool ended(pid_t pid) {
  siginfo_t info{};
  return ::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == pid;
}

// Whether the process has a file below `folder` open (what its descriptors point to, named or not).
bool has_open_below(pid_t pid, const std::filesystem::path& folder) {
  std::error_code ec;
  for (const auto& fd : std::filesystem::directory_iterator("/proc/" + std::to_string(pid) + "/fd", ec)) {
    std::error_code link_error;
    const auto target = std::filesystem::read_symlink(fd.path(), link_error).string();
    if (!link_error && target.starts_with(folder.string() + "/")) return true;
  }
  return false;
}

// A cell of n tasks in a row: a few MB of output, written after a second of reading.
std::string long_cell(int n) {
  std::string text = "mend: 1\nname: long\nagents:\n  - {id: arm1, kind: robot}\nhtn:\n  id: line\n  type: sequential\n"
                     "  children:\n";
  for (int i = 0; i < n; ++i) text += "    - {id: t" + std::to_string(i) + ", type: atomic, agents: {arm1: 2}}\n";
  return text;
}

}  // namespace

TEST(TemporaryFiles, AnOutputKilledWhileItIsWrittenLeavesNoTemporary) {
  TempDir dir;
  const auto cell = dir.file("long.yaml", long_cell(40000));
  const auto out = dir.path / "out";
  int caught = 0;
  for (int attempt = 0; attempt < 6 && caught == 0; ++attempt) {
    std::filesystem::remove_all(out);
    std::filesystem::create_directories(out);
    const pid_t pid = spawn_mend({"convert", cell.string(), "-o", (out / "long.json").string()});
    ASSERT_GT(pid, 0);
    while (!ended(pid) && !has_open_below(pid, out)) std::this_thread::sleep_for(std::chrono::microseconds(50));
    if (!ended(pid)) {
      ::kill(pid, SIGKILL);
      caught += wait_for_exit(pid) == 128 + SIGKILL;
    } else {
      EXPECT_EQ(wait_for_exit(pid), 0);
    }
    EXPECT_EQ(files_below(out), std::vector<std::string>{}) << "attempt " << attempt << " left files behind";
  }
  EXPECT_EQ(caught, 1) << "no kill landed while the output was being written";
}

TEST(TemporaryFiles, EvalEndedBySignalsLeavesNoScratchFolder) {
  for (const int signal : {SIGTERM, SIGHUP}) {
    TempDir tmp;
    const pid_t pid = spawn_mend({"eval", (source_dir() / "examples/suites/atv.yaml").string(), "--samples", "0"}, {}, {},
                                 {"TMPDIR=" + tmp.path.string()});
    ASSERT_GT(pid, 0);
    while (!ended(pid) && std::filesystem::is_empty(tmp.path))
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    ASSERT_FALSE(ended(pid)) << "eval ended before it made its scratch folder in $TMPDIR";
    std::this_thread::sleep_for(std::chrono::milliseconds(50));  // while it works in it
    ::kill(pid, signal);
    EXPECT_EQ(wait_for_exit(pid), 128 + signal) << "ended as the signal ends a process";
    EXPECT_TRUE(std::filesystem::is_empty(tmp.path)) << "signal " << signal << " left " << files_below(tmp.path).size()
                                                     << " files";
  }
}

TEST(TemporaryFiles, EvalEndedByASecondCtrlCLeavesNoScratchFolder) {
  TempDir tmp;
  const pid_t pid = spawn_mend({"eval", (source_dir() / "examples/suites/atv.yaml").string(), "--samples", "0"}, {}, {},
                               {"TMPDIR=" + tmp.path.string()});
  ASSERT_GT(pid, 0);
  while (!ended(pid) && std::filesystem::is_empty(tmp.path)) std::this_thread::sleep_for(std::chrono::microseconds(200));
  ASSERT_FALSE(ended(pid));
  ::kill(pid, SIGINT);
  ::kill(pid, SIGINT);
  const int code = wait_for_exit(pid);
  EXPECT_TRUE(code == 128 + SIGINT || code == 1) << code;  // ended at once, or stopped and reported first
  EXPECT_TRUE(std::filesystem::is_empty(tmp.path)) << files_below(tmp.path).size() << " files left";
}
