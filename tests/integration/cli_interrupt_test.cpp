// Ctrl-C (SIGINT) sent to running commands: the planning commands stop their search and report the best
// result so far, marked as interrupted, with their usual exit code; the others end at once.
#include "cli_support.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

namespace {
using namespace mend::test;

// A `mend` process with stdout and stderr in files and stdin from a pipe the test holds open.
struct Running {
  pid_t pid = -1;
  int stdin_writer = -1;
  TempDir dir;
};

void start(Running& run, const std::vector<std::string>& args) {
  std::vector<std::string> argv_strings{MEND_BINARY};
  argv_strings.insert(argv_strings.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& s : argv_strings) argv.push_back(s.data());
  argv.push_back(nullptr);
  int in[2];
  ASSERT_EQ(::pipe(in), 0);
  const auto out_path = run.dir.path / "stdout", err_path = run.dir.path / "stderr";
  run.pid = ::fork();
  ASSERT_GE(run.pid, 0);
  if (run.pid == 0) {
    ::dup2(in[0], 0);
    ::close(in[1]);
    ::dup2(::open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600), 1);
    ::dup2(::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600), 2);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  ::close(in[0]);
  run.stdin_writer = in[1];
}

// Whether the process has installed a SIGINT handler (bit SIGINT-1 of SigCgt in /proc/PID/status). Polls until
// it has, or until the process has ended (then false).
bool catches_sigint(pid_t pid) {
  for (;;) {
    std::ifstream status("/proc/" + std::to_string(pid) + "/status");
    std::string line;
    bool zombie = false;
    unsigned long long caught = 0;
    while (std::getline(status, line)) {
      if (line.starts_with("State:")) zombie = line.find('Z') != std::string::npos;
      if (line.starts_with("SigCgt:")) caught = std::stoull(line.substr(7), nullptr, 16);
    }
    if (caught & (1ull << (SIGINT - 1))) return true;
    if (zombie || !status.eof()) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

struct Ended {
  bool exited = false;
  int exit_code = -1;
  int signal = 0;
  RunResult output;
};

Ended finish(Running& run) {
  int status = 0;
  ::waitpid(run.pid, &status, 0);
  ::close(run.stdin_writer);
  Ended e;
  e.exited = WIFEXITED(status);
  e.exit_code = e.exited ? WEXITSTATUS(status) : -1;
  e.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  e.output.exit_code = e.exit_code;
  e.output.out = read_text(run.dir.path / "stdout");
  e.output.err = read_text(run.dir.path / "stderr");
  return e;
}

TEST(CliInterrupt, ScheduleStopsTheSearchAndReportsTheBestSoFar) {
  TempDir out;
  const auto written = (out.path / "plan.csv").string();
  // Three products of the ATV line: far more search than an hour allows, so only Ctrl-C ends it.
  Running run;
  ASSERT_NO_FATAL_FAILURE(start(run, {"schedule", example("atv.yaml"), "--products", "3", "--time-limit", "3600", "--json", "-o", written}));
  ASSERT_TRUE(catches_sigint(run.pid)) << "mend schedule ended before it could be interrupted";
  ASSERT_EQ(::kill(run.pid, SIGINT), 0);
  const Ended e = finish(run);
  ASSERT_TRUE(e.exited) << "killed by signal " << e.signal << "\n" << e.output.err;
  EXPECT_EQ(e.exit_code, 0) << e.output.err;  // the schedule found so far is complete and checked
  MEND_ASSERT_JSON(j, parse_json(e.output));
  EXPECT_EQ(j.at("exit_code"), 0);
  EXPECT_EQ(j.at("facts").at("interrupted"), 1);
  EXPECT_EQ(j.at("assignments").size(), 3u * 94u);
  EXPECT_TRUE(j.at("diagnostics").empty()) << j["diagnostics"].dump(2);
  // The file asked for is written whole: one header and one row per task.
  const std::string csv = read_text(written);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 3 * 94);
}

TEST(CliInterrupt, RecoverReportsTheBestPlanSoFar) {
  const auto scenario = source_dir() / "examples/scenarios/atv_engine_leak";
  Running run;
  ASSERT_NO_FATAL_FAILURE(start(run, {"recover", example("atv.yaml"), "--at", "871", "--contingency",
                                      (scenario / "contingency.yaml").string(), "--procedure",
                                      (scenario / "procedure.py").string(), "--time-limit", "3600"}));
  ASSERT_TRUE(catches_sigint(run.pid)) << "mend recover ended before it could be interrupted";
  ASSERT_EQ(::kill(run.pid, SIGINT), 0);
  const Ended e = finish(run);
  ASSERT_TRUE(e.exited) << "killed by signal " << e.signal << "\n" << e.output.err;
  EXPECT_EQ(e.exit_code, 0) << e.output.out << e.output.err;
  EXPECT_TRUE(contains(e.output.out, "interrupted (Ctrl-C): the search stopped early")) << e.output.out;
  EXPECT_TRUE(contains(e.output.out, "independent check: ok (0 errors)")) << e.output.out;
}

TEST(CliInterrupt, OtherCommandsEndAtOnce) {
  // `procedure check -` waits for its standard input, which the test never closes before Ctrl-C.
  Running run;
  ASSERT_NO_FATAL_FAILURE(
      start(run, {"procedure", "check", "-", "--cell", (source_dir() / "examples/procedures/screw_cell.yaml").string()}));
  ASSERT_EQ(::kill(run.pid, SIGINT), 0);
  const Ended e = finish(run);
  EXPECT_FALSE(e.exited) << "exit " << e.exit_code << "\n" << e.output.err;
  EXPECT_EQ(e.signal, SIGINT);
  EXPECT_TRUE(e.output.out.empty()) << e.output.out;
}

}  // namespace
