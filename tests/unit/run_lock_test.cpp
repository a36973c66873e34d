// One run, one live process: the run lock is held at once or refused naming the holder's pid, is not taken
// by the same run twice, leaves other runs free, and dies with its process (kill -9).
#include "repository_fixtures.hpp"
#include "test_support.hpp"

#include <mend/repository/repository.hpp>

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

namespace mend {
namespace {

TEST(RunLock, ASecondHolderIsRefusedAndTheLockIsFreeAgainAfterward) {
  test::TempDir dir;
  auto repo = test::repo::open_repo(dir.path / "mend.db");
  auto held = repo.lock_run(1);
  ASSERT_TRUE(held) << held.error().str();
  auto again = repo.lock_run(1);
  ASSERT_FALSE(again);
  EXPECT_EQ(again.error().kind, model::ErrorKind::unwritable);
  EXPECT_NE(again.error().message.find("run 1 is being run by process " + std::to_string(::getpid())),
            std::string::npos)
      << again.error().message;
  EXPECT_TRUE(repo.lock_run(2)) << "another run is free";
  { auto released = std::move(*held); }
  EXPECT_TRUE(repo.lock_run(1)) << "free once its holder let go";
  EXPECT_FALSE(repo.lock_run(0));
}

TEST(RunLock, TheLockDiesWithItsProcess) {
  test::TempDir dir;
  const auto file = dir.path / "mend.db";
  { auto created = test::repo::open_repo(file); }
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    auto repo = repository::Repository::open(file, repository::Repository::Open::existing);
    auto held = repo ? repo->lock_run(7) : std::unexpected(repo.error());
    const char ok = held ? 'y' : 'n';
    (void)::write(ready[1], &ok, 1);
    ::pause();
    ::_exit(0);
  }
  char ok = 0;
  ASSERT_EQ(::read(ready[0], &ok, 1), 1);
  ASSERT_EQ(ok, 'y');
  auto repo = test::repo::open_repo(file);
  auto refused = repo.lock_run(7);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("process " + std::to_string(child)), std::string::npos)
      << refused.error().message;
  ::kill(child, SIGKILL);
  ::waitpid(child, nullptr, 0);
  EXPECT_TRUE(repo.lock_run(7)) << "kill -9 freed it";
}

}  // namespace
}  // namespace mend
