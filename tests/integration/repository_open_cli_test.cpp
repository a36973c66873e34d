// The repository's file from the command line: readers answer while `mend run --review terminal` waits for its
// reviewer, a writer held up says why, paths that are not repositories are refused with nothing created, and
// review texts are checked at input so that every export reads back (docs/repository.md).
#include "cli_support.hpp"

#include <chrono>
#include <csignal>
#include <thread>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace mend::test;

namespace {

using Clock = std::chrono::steady_clock;

std::string atv() { return example("atv.yaml"); }
std::string screw_cell() { return (source_dir() / "examples/procedures/screw_cell.yaml").string(); }
std::string seeds() { return (source_dir() / "examples/repository").string(); }

RunResult run_repo(const std::filesystem::path& repo, std::vector<std::string> args, const RunSetup& setup = {}) {
  args.insert(args.end(), {"--repo", repo.string()});
  return run_mend(args, {}, setup);
}

void import_seeds(const std::filesystem::path& repo, const std::string& reviewer = "lead",
                  const std::string& reason = "") {
  std::vector<std::string> args{"repo", "import", seeds(), "--cell", atv(), "--cell", screw_cell(), "--approve",
                                "--reviewer", reviewer};
  if (!reason.empty()) args.insert(args.end(), {"--reason", reason});
  auto r = run_repo(repo, args);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
}

// `mend ARGS` left running with its standard input a pipe nobody writes to (a reviewer who has not answered
// yet), its standard error in a file; ended (SIGKILL) at destruction.
class Waiting {
 public:
  Waiting(const std::vector<std::string>& args, std::filesystem::path err) : err_(std::move(err)) {
    int fds[2];
    if (::pipe(fds) != 0) throw std::runtime_error("pipe failed");
    std::vector<std::string> strings{MEND_BINARY};
    strings.insert(strings.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& s : strings) argv.push_back(s.data());
    argv.push_back(nullptr);
    pid_ = ::fork();
    if (pid_ == 0) {
      ::dup2(fds[0], 0);
      ::close(fds[1]);
      const int err = ::open(err_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
      const int out = ::open("/dev/null", O_WRONLY);
      ::dup2(err, 2);
      ::dup2(out, 1);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
    ::close(fds[0]);
    input_ = fds[1];
  }
  ~Waiting() {
    ::close(input_);
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
  }
  Waiting(const Waiting&) = delete;
  Waiting& operator=(const Waiting&) = delete;

  // Waits (up to a minute) until its standard error holds `text`.
  bool wait_for(const std::string& text) const {
    const auto deadline = Clock::now() + std::chrono::seconds(60);
    while (Clock::now() < deadline) {
      if (contains(read_text(err_), text)) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return false;
  }
  std::string err() const { return read_text(err_); }

 private:
  std::filesystem::path err_;
  pid_t pid_ = -1;
  int input_ = -1;
};

}  // namespace

TEST(RepositoryOpenCli, ReadersAnswerWhileARunWaitsForItsReviewer) {
  TempDir dir;
  const auto repo = dir.path / "mend.db";
  import_seeds(repo);
  Waiting run({"run", atv(), "--scenario", (source_dir() / "examples/scenarios/atv_run/scenario.yaml").string(),
               "--repo", repo.string(), "--review", "terminal", "--reviewer", "alice", "--time-limit", "2"},
              dir.path / "run.err");
  ASSERT_TRUE(run.wait_for("approve it?")) << run.err();
  const std::vector<std::vector<std::string>> readers{{"review", "list", "--status", "all"},
                                                      {"review", "show", "1"},
                                                      {"repo", "search", "engine", "leak"},
                                                      {"repo", "show", "1", "--json"},
                                                      {"repo", "export"}};
  for (const auto& args : readers) {
    const auto start = Clock::now();
    auto r = run_repo(repo, args);
    const double took = std::chrono::duration<double>(Clock::now() - start).count();
    EXPECT_EQ(r.exit_code, 0) << args[0] << " " << args[1] << ": " << r.err;
    EXPECT_LT(took, 1.0) << args[0] << " " << args[1] << " waited for the writer";
  }
  // Another run (simulated reviewer) logs, stores and finishes meanwhile: the waiting run holds no write lock
  // while its reviewer thinks.
  const auto start = Clock::now();
  auto r = run_repo(repo, {"run", atv(), "--scenario", (source_dir() / "examples/scenarios/atv_run/scenario.yaml").string(),
                           "--time-limit", "2"});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_FALSE(contains(r.err, "database is locked")) << r.err;
  EXPECT_FALSE(contains(r.err, "write lock")) << r.err;
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - start).count(), 30.0);
  EXPECT_TRUE(contains(run.err(), "approve it?")) << run.err();
}

TEST(RepositoryOpenCli, PathsThatAreNotRepositoriesAreRefusedWithNothingCreated) {
  TempDir dir;
  const auto fifo = dir.path / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const bool had_journal = std::filesystem::exists("/dev/null-journal");
  const std::vector<std::pair<std::string, std::string>> paths{{"/dev/null", "is a character device"},
                                                               {"/dev/zero", "is a character device"},
                                                               {fifo.string(), "is a FIFO (named pipe)"},
                                                               {dir.path.string(), "is a directory"}};
  for (const auto& [path, kind] : paths) {
    for (const auto& args : std::vector<std::vector<std::string>>{
             {"repo", "search", "screw"}, {"review", "list"}, {"repo", "import", seeds(), "--cell", atv(), "--cell", screw_cell()}}) {
      auto r = run_repo(path, args);
      EXPECT_EQ(r.exit_code, 2) << path << " " << args[1] << ": " << r.err;
      EXPECT_TRUE(contains(r.err, path + ": error: " + kind + ", not a repository file")) << r.err;
    }
  }
  EXPECT_EQ(files_below(dir.path), std::vector<std::string>{"pipe"});
  if (!had_journal) EXPECT_FALSE(std::filesystem::exists("/dev/null-journal"));
  // An empty file is no repository either, also for the command that creates one.
  const auto empty = dir.file("empty.db", "");
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"review", "list"}, {"repo", "import", seeds(), "--cell", atv(), "--cell", screw_cell()}}) {
    auto r = run_repo(empty, args);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_TRUE(contains(r.err, "empty.db: error: is not a mend repository (an empty file")) << r.err;
  }
  EXPECT_EQ(std::filesystem::file_size(empty), 0u);
}

TEST(RepositoryOpenCli, ReviewTextsThatWouldNotReadBackAreRefusedAtInput) {
  TempDir dir;
  const auto repo = dir.path / "mend.db";
  auto r = run_repo(repo, {"repo", "import", seeds(), "--cell", atv(), "--cell", screw_cell()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string before = read_file(repo);
  struct Case {
    std::vector<std::string> args;
    std::vector<std::pair<std::string, std::string>> environment;
    std::string message;
  };
  const std::vector<Case> cases{
      {{"review", "approve", "1", "--cell", screw_cell(), "--reviewer", "bo\xff"}, {},
       "mend review approve: --reviewer is not UTF-8 (byte 0xff at byte offset 2): give it as UTF-8 text on one line"},
      {{"review", "approve", "1", "--cell", screw_cell(), "--reviewer", "bo", "--reason", "ok\x1b[2J"}, {},
       "mend review approve: --reason holds the control character U+001B at byte offset 2"},
      {{"review", "reject", "1", "--reason", "no"}, {{"USER", "\xc3("}},
       "mend review reject: $USER is not UTF-8 (byte 0xc3 at byte offset 0)"},
      {{"review", "reject", "1", "--reviewer", "a\rb", "--reason", "no"}, {},
       "--reviewer holds the control character U+000D at byte offset 1"},
      {{"repo", "import", seeds(), "--cell", atv(), "--cell", screw_cell(), "--approve", "--reviewer", "x",
        "--reason", std::string(2001, 'r')},
       {},
       "mend repo import: --reason is 2001 bytes long, more than the limit of 2000"}};
  for (const auto& c : cases) {
    auto got = run_repo(repo, c.args, {.environment = c.environment});
    EXPECT_EQ(got.exit_code, 2) << c.message << ": " << got.err;
    EXPECT_TRUE(contains(got.err, c.message)) << got.err;
  }
  EXPECT_EQ(read_file(repo), before) << "nothing was stored";
  r = run_mend({"instruct", "r1 moves away\xfe (10 s).", atv(), "--contingency",
                (source_dir() / "examples/scenarios/atv_engine_leak/contingency.yaml").string(), "--at", "50", "--repo",
                repo.string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "mend instruct: the instruction is not UTF-8 (byte 0xfe at byte offset 13)")) << r.err;
}

TEST(RepositoryOpenCli, UnusualButValidReviewTextsSurviveExportAndImport) {
  TempDir dir;
  const auto repo = dir.path / "mend.db";
  import_seeds(repo, "Zoë \"Z\" O'Brien \\ 李", "checked\ton the cell — ✓ 🚀\nsecond line, \"quoted\" \\n");
  auto r = run_repo(repo, {"repo", "export", "--out", (dir.path / "out").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(read_text(dir.path / "out" / "recovery_engine_leak.py"),
                       "# repository.reviewer: \"Zoë \\\"Z\\\" O'Brien \\\\ 李\"\n"
                       "# repository.reason: \"checked\ton the cell — ✓ 🚀\\nsecond line, \\\"quoted\\\" \\\\n\"\n"))
      << read_text(dir.path / "out" / "recovery_engine_leak.py");
  r = run_repo(dir.path / "again.db", {"repo", "import", (dir.path / "out").string(), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  MEND_ASSERT_JSON(j, parse_json(r));
  EXPECT_EQ(j.at("imported"), 16);
}
