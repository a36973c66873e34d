// Options that mean one thing on every command: a cell in every form `mend validate` takes (a file, or the
// authors' three files) wherever a cell is read, --cell always a file and --cell-name a cell's name, and
// outputs that never replace a file the command read, whichever way it was read.
#include "cli_support.hpp"
#include "run_support.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <map>
#include <thread>

namespace {
using namespace mend::test;
namespace fs = std::filesystem;

std::string engine_leak() { return (source_dir() / "examples/scenarios/atv_engine_leak/contingency.yaml").string(); }
std::string atv_seeds() { return (source_dir() / "examples/repository").string(); }

// The ATV cell as the authors' three files in `dir` (named after the cell, whose name they give).
struct AuthorsAtv {
  fs::path htn, task_model, problem;
  explicit AuthorsAtv(const fs::path& dir)
      : htn(dir / "atv_line_htn.yaml"),
        task_model(dir / "atv_line_task_model.yaml"),
        problem(dir / "atv_line_problem_description.yaml") {
    auto r = run_mend({"convert", example("atv.yaml"), "--to", "authors", "-o", dir.string(), "--stem", "atv_line"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
  }
  [[nodiscard]] std::vector<std::string> three() const {
    return {"--htn", htn.string(), "--task-model", task_model.string(), "--problem", problem.string()};
  }
};

std::vector<std::string> with(std::vector<std::string> args, const std::vector<std::string>& more) {
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

// One entry of the engine leak's procedure imported for the ATV cell, proposed; its id.
long long imported(const fs::path& repo, const std::vector<std::string>& cell) {
  const auto r = run_mend(with({"repo", "import", (fs::path(atv_seeds()) / "atv_part_engine_leak.py").string(),
                                "--repo", repo.string(), "--json"},
                               cell));
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  auto j = parse_json(r);
  return j ? j->at("procedures").at(0).at("entry").get<long long>() : 0;
}

}  // namespace

TEST(CliOptions, ReviewAndRepoTakeACellInTheAuthorsThreeFiles) {
  TempDir dir;
  const AuthorsAtv authors(dir.path);
  const auto repo = dir.path / "mend.db";
  const long long id = imported(repo, authors.three());
  ASSERT_GT(id, 0);
  auto r = run_mend(with({"review", "approve", std::to_string(id), "--reviewer", "alice", "--repo", repo.string()},
                         authors.three()));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "approved by alice")) << r.out;
  r = run_mend(with({"repo", "search", "--contingency", engine_leak(), "--repo", repo.string(), "--json"},
                    authors.three()));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  MEND_ASSERT_JSON(found, parse_json(r));
  EXPECT_EQ(found.at("searches").at(0).at("cell"), "atv_line");
  EXPECT_EQ(found.at("searches").at(0).at("matches").size(), 1u);
  // An edit checked against the cell given as its problem description.
  const auto edit = dir.path / "edit.py";
  fs::copy_file(fs::path(atv_seeds()) / "atv_part_engine_leak.py", edit);
  r = run_mend({"review", "edit", std::to_string(id), edit.string(), "--cell", authors.problem.string(), "--repo",
                repo.string()});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  // Half the three files is a usage error naming the missing ones.
  r = run_mend({"review", "approve", std::to_string(id), "--reviewer", "alice", "--repo", repo.string(), "--htn",
                authors.htn.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "--htn, --task-model, --problem")) << r.err;
}

TEST(CliOptions, ACellNameIsCellNameAndCellIsAlwaysAFile) {
  TempDir dir;
  const auto repo = dir.path / "mend.db";
  ASSERT_GT(imported(repo, {"--cell", example("atv.yaml")}), 0);
  for (const auto& command : {std::vector<std::string>{"review", "list"}, std::vector<std::string>{"repo", "export", "--status", "proposed"}}) {
    auto r = run_mend(with(command, {"--cell-name", "atv_line", "--repo", repo.string()}));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "engine")) << r.out;
    r = run_mend(with(command, {"--cell-name", "another_cell", "--repo", repo.string()}));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_FALSE(contains(r.out, "engine")) << r.out;
    // --cell names a file: a cell's name there is refused.
    r = run_mend(with(command, {"--cell", "atv_line", "--repo", repo.string()}));
    EXPECT_EQ(r.exit_code, 2) << r.out;
  }
}

TEST(CliOptions, ProposeTakesExampleCellsInTheAuthorsThreeFiles) {
  TempDir dir;
  const AuthorsAtv authors(dir.path);
  const auto repo = dir.path / "mend.db";
  ASSERT_EQ(run_mend({"repo", "import", atv_seeds(), "--cell", example("atv.yaml"), "--cell",
                      (source_dir() / "examples/procedures/screw_cell.yaml").string(), "--approve", "--reviewer",
                      "lead", "--repo", repo.string()})
                .exit_code,
            0);
  auto r = run_mend({"propose", example("atv.yaml"), "--at", "871", "--contingency", engine_leak(), "--repo",
                     repo.string(), "--time-limit", "1", "--example-htn", authors.htn.string(), "--example-task-model",
                     authors.task_model.string(), "--example-problem", authors.problem.string(), "--json"});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  r = run_mend({"propose", example("atv.yaml"), "--at", "871", "--contingency", engine_leak(), "--repo",
                repo.string(), "--example-htn", authors.htn.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "--example-htn, --example-task-model and --example-problem")) << r.err;
}

// The HTN and task model a problem description names are read too, so no output replaces them; nor does one
// replace the repository a command opened.
TEST(CliOptions, NoOutputReplacesAFileReadBesideAnotherOrTheRepository) {
  TempDir dir;
  const AuthorsAtv authors(dir.path);
  const auto repo = dir.path / "mend.db";
  seed_repository(repo);
  const std::string htn_before = read_file(authors.htn), repo_before = read_file(repo);
  auto r = run_mend({"run", authors.problem.string(), "--scenario", run_scenario(), "--repo", repo.string(),
                     "--report", authors.htn.string()});
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_TRUE(contains(r.err, "refusing to write '" + authors.htn.string() + "'")) << r.err;
  EXPECT_EQ(read_file(authors.htn), htn_before);
  r = run_mend({"schedule", authors.problem.string(), "--time-limit", "1", "--gantt", authors.task_model.string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "it is the input '" + authors.task_model.string() + "'")) << r.err;
  r = run_mend({"recover", example("atv.yaml"), "--at", "871", "--contingency", engine_leak(), "--from-repo", "--repo",
                repo.string(), "--time-limit", "1", "--out", repo.string()});
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_TRUE(contains(r.err, "refusing to write '" + repo.string() + "'")) << r.err;
  EXPECT_EQ(read_file(repo), repo_before);
}

// Ctrl-C while the outputs are written: the command finishes writing them, then ends as Ctrl-C ends it;
// no output is left half-written and no temporary file is left behind. The second output is a FIFO, so the
// test knows when the writing is under way (its reader opens) and sends Ctrl-C then.
TEST(CliOptions, CtrlCDuringAWriteLeavesEveryOutputWholeAndNoTemporary) {
  TempDir dir;
  const auto repo = dir.path / "mend.db";
  ASSERT_EQ(run_mend({"repo", "import", atv_seeds(), "--cell", example("atv.yaml"), "--repo", repo.string()}).exit_code, 0);
  const auto out = dir.path / "out";
  fs::create_directories(out);
  // The export names its files by procedure: the last one in name order becomes a FIFO.
  ASSERT_EQ(run_mend({"repo", "export", "--status", "proposed", "--out", out.string(), "--repo", repo.string()}).exit_code, 0);
  std::vector<std::string> names = files_below(out);
  ASSERT_GE(names.size(), 2u);
  std::map<std::string, std::string> whole;
  for (const auto& n : names) whole[n] = read_file(out / n);
  fs::remove_all(out);
  fs::create_directories(out);
  const fs::path fifo = out / names.back();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);

  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::signal(SIGINT, SIG_DFL);  // as a terminal's Ctrl-C finds it, whatever the test runner set
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    const std::string exe = MEND_BINARY;
    const std::vector<std::string> args{exe, "repo", "export", "--status", "proposed", "--out", out.string(), "--repo", repo.string()};
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  // Should mend end without opening the FIFO, the test's open would wait for ever: a watchdog opens its
  // writing end once mend has ended.
  std::thread watchdog([pid, fifo] {
    siginfo_t info{};
    ::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOWAIT);
    if (const int fd = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK); fd >= 0) ::close(fd);
  });
  struct JoinAtEnd {
    std::thread& thread;
    ~JoinAtEnd() { thread.join(); }
  } join_at_end{watchdog};
  const int reader = ::open(fifo.c_str(), O_RDONLY);  // returns once mend opened the FIFO to write it
  ASSERT_GE(reader, 0);
  ASSERT_EQ(::kill(pid, SIGINT), 0);
  std::string piped;
  char buffer[4096];
  for (ssize_t n; (n = ::read(reader, buffer, sizeof buffer)) > 0;) piped.append(buffer, static_cast<std::size_t>(n));
  ::close(reader);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGINT) << "status " << status;
  EXPECT_EQ(piped, whole[names.back()]);
  for (const auto& n : names) {
    if (n == names.back()) continue;
    EXPECT_EQ(read_file(out / n), whole[n]) << n << " is not whole";
  }
  EXPECT_EQ(files_below(out), names) << "a temporary file was left behind";
}
