// The run log under unlucky conditions: a run stopped with Ctrl-C resumes to the trace and the log of an
// uninterrupted run; two resumes of one run at once give one winner and an intact log; a trace that cannot
// be written stops the run with an error naming it, and the run resumes; a run resumes from another folder.
#include "run_support.hpp"

#include <mend/repository/repository.hpp>

#include <chrono>
#include <random>

using namespace mend::test;

namespace {

// Run 1's log as (kind, body) lines, in order; empty when the file holds no run 1.
std::vector<std::string> log_of(const std::filesystem::path& repo) {
  auto opened = mend::repository::Repository::open(repo, mend::repository::Repository::Open::existing);
  if (!opened) return {};
  auto run = opened->run(1);
  if (!run) return {};
  std::vector<std::string> lines;
  for (const auto& r : run->records) lines.push_back(r.kind + " " + r.body);
  return lines;
}

// Whether the file holds run 1, not finished.
bool unfinished(const std::filesystem::path& repo) {
  auto opened = mend::repository::Repository::open(repo, mend::repository::Repository::Open::existing);
  if (!opened) return false;
  auto run = opened->run(1);
  return run && !run->finished_at;
}

// The run with the example scenario, once whole, as the reference of every test here.
struct Reference {
  TempDir dir;
  std::filesystem::path seeded = dir.path / "seed.db";
  std::string trace;
  std::vector<std::string> log;
  double run_s = 0;

  Reference() {
    seed_repository(seeded);
    const auto started = std::chrono::steady_clock::now();
    auto whole = run_to(dir.path / "whole.db", dir.path / "whole.jsonl");
    run_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    EXPECT_EQ(whole.exit_code, 0) << whole.err;
    trace = read_text(dir.path / "whole.jsonl");
    log = log_of(dir.path / "whole.db");
  }

  // A run from a copy of the seeded repository, stopped by `signal` after `after_s` (0: not stopped).
  RunResult run_to(const std::filesystem::path& repo, const std::filesystem::path& trace_file, double after_s = 0,
                   int signal = SIGKILL) const {
    std::filesystem::copy_file(seeded, repo, std::filesystem::copy_options::overwrite_existing);
    return run_mend({"run", example("atv.yaml"), "--scenario", run_scenario(), "--repo", repo.string(), "--trace",
                     trace_file.string(), "--time-limit", "2"},
                    {}, {.kill_after_s = after_s, .kill_signal = signal});
  }

  // A run stopped part-way (by `signal`, at a random moment) that logged itself and did not finish; false
  // when no try in 20 landed inside the run.
  bool stopped_run(const std::filesystem::path& repo, std::mt19937_64& rng, int signal = SIGKILL) const {
    std::uniform_real_distribution<double> moment(0.1 * run_s, 0.9 * run_s);
    for (int attempt = 0; attempt < 20; ++attempt) {
      auto stopped = run_to(repo, dir.path / "stopped.jsonl", moment(rng), signal);
      if (stopped.exit_code != 0 && unfinished(repo)) return true;
    }
    return false;
  }
};

// A `mend` process started without waiting for it, its output in files of its own folder.
struct Started {
  pid_t pid = -1;
  TempDir dir;
};

void start(Started& child, const std::vector<std::string>& args) {
  child.pid = spawn_mend(args, child.dir.path / "stdout", child.dir.path / "stderr");
  ASSERT_GT(child.pid, 0);
}

RunResult wait_for(Started& child) {
  const int code = wait_for_exit(child.pid);
  return {code, read_text(child.dir.path / "stdout"), read_text(child.dir.path / "stderr")};
}

}  // namespace

// Ctrl-C at random moments: the run says it was interrupted (exit 1), and --resume ends it with the trace and
// the log an uninterrupted run writes. A Ctrl-C that lands before mend catches it ends the process at once,
// as kill -9 does; a run interrupted while it was planning takes no plan cut short by it.
TEST(RunLog, ARunStoppedWithCtrlCResumesToTheTraceOfAnUninterruptedRun) {
  const Reference reference;
  ASSERT_FALSE(reference.log.empty());
  std::mt19937_64 rng(28);
  std::uniform_real_distribution<double> moment(0.02 * reference.run_s, reference.run_s);
  std::size_t resumed = 0, caught = 0;
  for (int trial = 0; trial < 16; ++trial) {
    const auto repo = reference.dir.path / ("interrupted" + std::to_string(trial) + ".db");
    const auto trace = reference.dir.path / ("resumed" + std::to_string(trial) + ".jsonl");
    auto interrupted = reference.run_to(repo, trace, moment(rng), SIGINT);
    if (interrupted.exit_code == 0 || !contains(interrupted.err, "run 1 is logged")) continue;  // before or after it
    if (interrupted.exit_code == 1) {
      EXPECT_TRUE(contains(interrupted.err, "continue it with: mend run --resume 1")) << interrupted.err;
      ++caught;
    }
    auto again = run_mend({"run", "--resume", "1", "--repo", repo.string(), "--trace", trace.string()});
    if (again.exit_code == 2 && contains(again.err, "nothing to resume")) continue;  // stopped while it ended
    ASSERT_EQ(again.exit_code, 0) << "trial " << trial << ": " << interrupted.err << "\n" << again.err;
    EXPECT_EQ(read_text(trace), reference.trace) << "trial " << trial;
    EXPECT_EQ(log_of(repo), reference.log) << "trial " << trial;
    ++resumed;
  }
  std::cout << "Ctrl-C test: 16 interrupts in a " << reference.run_s << " s run: " << caught
            << " caught by the run, " << resumed << " resumed to the same trace and log\n";
  EXPECT_GE(caught, 4u) << "too few interrupts landed inside the run";
}

// Two resumes of one run at once: exactly one runs it, the other refuses at once (exit 2) naming the run,
// the holder's pid and what to do; the log ends as the uninterrupted run's. 14 trials.
TEST(RunLog, TwoResumesOfOneRunAtOnceGiveOneWinnerAndAnIntactLog) {
  const Reference reference;
  std::mt19937_64 rng(14);
  std::size_t refused_while_held = 0;
  for (int trial = 0; trial < 14; ++trial) {
    const auto repo = reference.dir.path / ("twice" + std::to_string(trial) + ".db");
    ASSERT_TRUE(reference.stopped_run(repo, rng)) << "no kill landed inside the run";
    const auto before = log_of(repo);
    Started first, second;
    const std::vector<std::string> resume = {"run", "--resume", "1", "--repo", repo.string(), "--trace"};
    auto with_trace = [&](const Started& s) {
      auto args = resume;
      args.push_back((s.dir.path / "trace.jsonl").string());
      return args;
    };
    ASSERT_NO_FATAL_FAILURE(start(first, with_trace(first)));
    ASSERT_NO_FATAL_FAILURE(start(second, with_trace(second)));
    const RunResult a = wait_for(first), b = wait_for(second);
    const bool a_won = a.exit_code == 0;
    ASSERT_NE(a_won, b.exit_code == 0) << "trial " << trial << ": exactly one must win\n" << a.err << "\n" << b.err;
    const RunResult& loser = a_won ? b : a;
    const Started& winner = a_won ? first : second;
    EXPECT_EQ(loser.exit_code, 2) << loser.err;
    if (contains(loser.err, "run 1 is being run by")) {
      ++refused_while_held;
      // The holder's pid, unless it was caught taking its lock.
      if (!contains(loser.err, "by another process"))
        EXPECT_TRUE(contains(loser.err, "run 1 is being run by process " + std::to_string(winner.pid))) << loser.err;
      EXPECT_TRUE(contains(loser.err, "wait for that process to end")) << loser.err;
    } else {
      EXPECT_TRUE(contains(loser.err, "nothing to resume")) << "started after the winner ended:\n" << loser.err;
    }
    EXPECT_EQ(read_text(winner.dir.path / "trace.jsonl"), reference.trace) << "trial " << trial;
    EXPECT_EQ(log_of(repo), reference.log) << "trial " << trial << " (the log held " << before.size() << " records)";
  }
  std::cout << "two resumes at once, 14 trials: " << refused_while_held
            << " refused while the other held the run, the rest after it ended\n";
  EXPECT_GE(refused_while_held, 7u) << "the two resumes seldom overlapped";
}

// A trace that cannot be written (/dev/full, as a full file system): the run stops with an error naming the
// trace file and the cause (exit 2), stays unfinished in its log, and resumes with another trace to the
// uninterrupted run's. (A file-size limit would stop the repository's own writes first.)
TEST(RunLog, ATraceThatCannotBeWrittenStopsTheRunNamingTheFile) {
  const Reference reference;
  const auto repo = reference.dir.path / "full.db";
  std::filesystem::copy_file(reference.seeded, repo);
  auto full = run_mend({"run", example("atv.yaml"), "--scenario", run_scenario(), "--repo", repo.string(), "--trace",
                        "/dev/full", "--time-limit", "2"});
  EXPECT_EQ(full.exit_code, 2) << full.err;
  EXPECT_TRUE(contains(full.err, "cannot write the trace to '/dev/full' (No space left on device)")) << full.err;
  EXPECT_TRUE(contains(full.err, "continue it with mend run --resume 1 --repo " + repo.string() + " --trace FILE"))
      << full.err;

  // Resumed onto /dev/full too: the replay stops at its first line, and the log is left as it was.
  const auto logged = log_of(repo);
  auto again = run_mend({"run", "--resume", "1", "--repo", repo.string(), "--trace", "/dev/full"});
  EXPECT_EQ(again.exit_code, 2) << again.err;
  EXPECT_TRUE(contains(again.err, "cannot write the trace to '/dev/full'")) << again.err;
  EXPECT_EQ(log_of(repo), logged);

  const auto trace = reference.dir.path / "whole_again.jsonl";
  auto resumed = run_mend({"run", "--resume", "1", "--repo", repo.string(), "--trace", trace.string()});
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(read_text(trace), reference.trace);
  EXPECT_EQ(log_of(repo), reference.log);
}

// An output that is an input of the run (the repository, the cell) is refused before anything is written.
TEST(RunLog, AnOutputThatIsAnInputIsRefusedBeforeTheRun) {
  const Reference reference;
  const auto repo = reference.dir.path / "same.db";
  std::filesystem::copy_file(reference.seeded, repo);
  const auto size = std::filesystem::file_size(repo);
  auto r = run_mend({"run", example("atv.yaml"), "--scenario", run_scenario(), "--repo", repo.string(), "--trace",
                     repo.string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "refusing to write '" + repo.string() + "': it is the input")) << r.err;
  EXPECT_EQ(std::filesystem::file_size(repo), size);
  EXPECT_TRUE(log_of(repo).empty()) << "no run was logged";
}

// The log keeps the paths of the run's files absolute: a run started with relative paths resumes from
// another folder, and writes its logged trace where the first one was.
TEST(RunLog, ARunStartedWithRelativePathsResumesFromAnotherFolder) {
  const Reference reference;
  const auto folder = reference.dir.path / "here";
  std::filesystem::create_directories(folder / "cells");
  std::filesystem::copy_file(example("atv.yaml"), folder / "cells/atv.yaml");
  std::filesystem::copy_file(run_scenario(), folder / "scenario.yaml");
  std::filesystem::copy_file(reference.seeded, folder / "mend.db");
  const std::vector<std::string> args = {"run", "cells/atv.yaml", "--scenario", "scenario.yaml", "--repo", "mend.db",
                                         "--trace", "run.jsonl", "--time-limit", "2"};
  bool stopped = false;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> moment(0.1 * reference.run_s, 0.9 * reference.run_s);
  for (int attempt = 0; attempt < 20 && !stopped; ++attempt) {
    std::filesystem::copy_file(reference.seeded, folder / "mend.db", std::filesystem::copy_options::overwrite_existing);
    auto killed = run_mend(args, {}, {.kill_after_s = moment(rng), .working_directory = folder});
    stopped = killed.exit_code == 128 + SIGKILL && unfinished(folder / "mend.db");
  }
  ASSERT_TRUE(stopped) << "no kill landed inside the run";
  const auto elsewhere = reference.dir.path / "elsewhere";
  std::filesystem::create_directories(elsewhere);
  auto resumed = run_mend({"run", "--resume", "1", "--repo", (folder / "mend.db").string()}, {},
                          {.working_directory = elsewhere});
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(read_text(folder / "run.jsonl"), reference.trace) << "the logged trace, where the run started";
  EXPECT_TRUE(std::filesystem::is_empty(elsewhere));
}
