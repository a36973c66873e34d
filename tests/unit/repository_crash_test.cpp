// The repository survives kill -9 in the middle of a write: a child process proposes and approves in a loop
// (each proposal with a large attempt, so most of its time is spent inside transactions) and is killed at
// random points; afterwards the file opens, everything the child saw committed as approved is approved, and
// no row is half-written (every proposal has its attempt and its search words, every approval its review).
#include "repository_fixtures.hpp"

#include <random>
#include <set>

#include <csignal>
#include <sys/wait.h>
#include <unistd.h>

using namespace mend;
using namespace mend::test;
using namespace mend::test::repo;

namespace {

// The child: writes until killed, reporting each approved id on `report` once approve() has returned.
[[noreturn]] void write_forever(const std::filesystem::path& file, int report, unsigned seed) {
  auto repo = repository::Repository::open(file);
  if (!repo) _exit(3);
  std::mt19937 rng(seed);
  for (;;) {
    model::Attempt attempt{.generator = "llm-code",
                           .prompt = std::string(20000 + rng() % 200000, 'p'),
                           .raw_answer = collision,
                           .outcome = model::AttemptOutcome::valid};
    auto id = repo->propose(proposal(collision, repository::Source::llm_code), {attempt});
    if (!id) _exit(4);
    if (rng() % 4 == 0) continue;  // some stay proposed
    if (!repo->approve(*id, approval())) _exit(5);
    const long long value = *id;
    if (write(report, &value, sizeof value) != static_cast<ssize_t>(sizeof value)) _exit(6);
  }
}

}  // namespace

TEST(RepositoryCrash, SurvivesKillNineInTheMiddleOfWrites) {
  test::TempDir dir;
  const auto file = dir.path / "mend.db";
  { auto created = open_repo(file); }
  std::mt19937 rng(20261215);
  std::set<long long> approved;
  int rounds_with_writes = 0;
  for (int round = 0; round < 12; ++round) {
    int fds[2];
    ASSERT_EQ(pipe(fds), 0);
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      close(fds[0]);
      write_forever(file, fds[1], static_cast<unsigned>(round));
    }
    close(fds[1]);
    // Wait for the first approval (the child is writing), then kill it a random moment later.
    long long value = 0;
    ASSERT_EQ(read(fds[0], &value, sizeof value), static_cast<ssize_t>(sizeof value)) << "the child wrote nothing";
    approved.insert(value);
    usleep(static_cast<useconds_t>(rng() % 40000));
    ASSERT_EQ(kill(child, SIGKILL), 0);
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "the child ended by itself: " << status;
    while (read(fds[0], &value, sizeof value) == static_cast<ssize_t>(sizeof value)) approved.insert(value);
    close(fds[0]);
    ++rounds_with_writes;

    // The file opens; nothing approved is lost; nothing is half-written.
    auto repo = repository::Repository::open(file);
    ASSERT_TRUE(repo) << repo.error().str();
    EXPECT_EQ(sql_value(file, "PRAGMA integrity_check"), "ok");
    auto all = repo->list();
    ASSERT_TRUE(all) << all.error().str();  // every row's code parses
    for (long long id : approved) {
      auto e = repo->get(id);
      ASSERT_TRUE(e) << "approved entry " << id << " is gone after round " << round;
      EXPECT_EQ(e->status, repository::Status::approved) << id;
    }
    for (const auto& e : *all) {
      EXPECT_EQ(e.procedure, parsed(collision)) << e.id;
      if (e.status == repository::Status::approved) {
        EXPECT_TRUE(e.review && e.review->reviewer == "alice") << e.id;
      }
    }
    EXPECT_EQ(sql_value(file, "SELECT count(*) FROM procedures p WHERE NOT EXISTS "
                              "(SELECT 1 FROM attempts a WHERE a.procedure = p.id)"),
              "0");
    EXPECT_EQ(sql_value(file, "SELECT count(*) FROM procedure_words"), std::to_string(all->size()));
    EXPECT_EQ(sql_value(file, "SELECT count(*) FROM attempts"), std::to_string(all->size()));
  }
  EXPECT_EQ(rounds_with_writes, 12);
  std::cout << "kill -9 test: 12 kills, " << approved.size() << " approvals seen committed, all kept\n";
}
