// Opening the repository: readers never take the write lock and read a file in a read-only folder; a file
// that is not a repository (another program's SQLite file, a device, a folder, an empty file) is refused with
// nothing written to it or beside it; the free texts of a review are checked before they are stored
// (docs/repository.md).
#include "repository_fixtures.hpp"

#include <mend/execute/pipeline.hpp>
#include <mend/repository/files.hpp>

#include <fstream>
#include <sstream>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace mend;
using namespace mend::test;
using namespace mend::test::repo;
using repository::Repository;
using repository::Status;

namespace {



// Another process's write transaction, as `mend run --review terminal` holds one while its reviewer decides:
// a connection of its own with the write lock taken and a row written but not committed.
class HeldWriteLock {
 public:
  explicit HeldWriteLock(const std::filesystem::path& file) {
    sqlite3_open(file.c_str(), &db_);
    char* message = nullptr;
    if (sqlite3_exec(db_, "BEGIN IMMEDIATE; INSERT INTO runs (header, started_at) VALUES ('{}', 'now')", nullptr,
                     nullptr, &message) != SQLITE_OK)
      ADD_FAILURE() << "could not take the write lock: " << (message ? message : "?");
    sqlite3_free(message);
  }
  ~HeldWriteLock() {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    sqlite3_close(db_);
  }
  HeldWriteLock(const HeldWriteLock&) = delete;
  HeldWriteLock& operator=(const HeldWriteLock&) = delete;

 private:
  sqlite3* db_ = nullptr;
};

// A repository with one approved and one proposed entry.
void fill(const std::filesystem::path& file) {
  auto repo = open_repo(file);
  auto id = repo.propose(proposal(screw_missing, repository::Source::seed));
  ASSERT_TRUE(id) << id.error().str();
  ASSERT_TRUE(repo.approve(*id, approval()));
  ASSERT_TRUE(repo.propose(proposal(r2_down)));
}

// Reads the repository as `review list`, `repo search` and `repo show` do; the error, or "" when all worked.
std::string read_everything(const std::filesystem::path& file) {
  auto repo = Repository::open(file, Repository::Open::read);
  if (!repo) return repo.error().str();
  auto all = repo->list();
  if (!all) return all.error().str();
  if (all->size() != 2) return "expected 2 entries, found " + std::to_string(all->size());
  auto found = repo->search({parsed(screw_missing).contingency, "screw_cell", {}, 3});
  if (!found) return found.error().str();
  if (found->size() != 1) return "expected 1 match, found " + std::to_string(found->size());
  auto shown = repo->attempts(1);
  return shown ? "" : shown.error().str();
}

// Everything about a file that a write would change, and the names beside it.
struct Snapshot {
  std::string bytes;
  std::filesystem::file_time_type mtime;
  std::vector<std::string> folder;
  bool operator==(const Snapshot&) const = default;
};
Snapshot snapshot(const std::filesystem::path& file) {
  return {read_file(file), std::filesystem::last_write_time(file), files_below(file.parent_path())};
}

constexpr Repository::Open all_modes[] = {Repository::Open::create, Repository::Open::existing, Repository::Open::read};

// Runs `work` in a child process as user nobody when this process is root (root may write anywhere, so a
// read-only folder would not be read-only to it); the child's exit code (0 = `work` returned "").
int as_unprivileged(const std::function<std::string()>& work) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (::geteuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0)) ::_exit(3);
    const std::string error = work();
    if (!error.empty()) std::fprintf(stderr, "%s\n", error.c_str());
    ::_exit(error.empty() ? 0 : 1);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace

TEST(RepositoryOpen, ReadersAnswerAtOnceWhileAnotherProcessHoldsTheWriteLock) {
  TempDir dir;
  const auto file = dir.path / "mend.db";
  fill(file);
  HeldWriteLock writer(file);
  // The writer holds its lock to the end of the test: a reader that waited for it would time out and fail.
  EXPECT_EQ(read_everything(file), "");
  // Opening to write takes no lock either, until something is written (the read side of `mend run`).
  auto repo = Repository::open(file, Repository::Open::existing);
  ASSERT_TRUE(repo) << repo.error().str();
  ASSERT_TRUE(repo->list());
  // A write waits for the lock (how long is measured in bench/, not here), then says who holds it and what to do.
  auto id = repo->propose(proposal(collision));
  ASSERT_FALSE(id);
  EXPECT_EQ(id.error().kind, model::ErrorKind::unwritable);
  EXPECT_NE(id.error().message.find(file.string() + ": another process is writing to the repository"),
            std::string::npos)
      << id.error().message;
  EXPECT_NE(id.error().message.find("run this again when that process has finished"), std::string::npos);
}

TEST(RepositoryOpen, AReaderWritesNothingAndItsWritesAreRefused) {
  TempDir dir;
  const auto file = dir.path / "mend.db";
  fill(file);
  const Snapshot before = snapshot(file);
  {
    auto repo = Repository::open(file, Repository::Open::read);
    ASSERT_TRUE(repo) << repo.error().str();
    auto id = repo->propose(proposal(collision));
    ASSERT_FALSE(id);
    EXPECT_NE(id.error().message.find("opened for reading only"), std::string::npos) << id.error().message;
    EXPECT_EQ(read_file(file), before.bytes);
  }
  EXPECT_EQ(read_file(file), before.bytes);
  EXPECT_EQ(std::filesystem::last_write_time(file), before.mtime);
}

TEST(RepositoryOpen, AFileInAReadOnlyFolderOrAReadOnlyFileCanBeRead) {
  TempDir dir;
  const auto folder = dir.path / "shelf";
  std::filesystem::create_directory(folder);
  const auto file = folder / "mend.db";
  fill(file);
  ASSERT_EQ(::chmod(dir.path.c_str(), 0755), 0);
  ASSERT_EQ(::chmod(file.c_str(), 0444), 0);
  // A read-only file in a folder anyone may write to.
  ASSERT_EQ(::chmod(folder.c_str(), 0777), 0);
  EXPECT_EQ(as_unprivileged([&] { return read_everything(file); }), 0);
  // The same in a read-only folder, where no -wal or -shm file can be made.
  for (const auto& left : files_below(folder))
    if (left != "mend.db") std::filesystem::remove(folder / left);
  ASSERT_EQ(::chmod(folder.c_str(), 0555), 0);
  EXPECT_EQ(as_unprivileged([&] { return read_everything(file); }), 0);
  EXPECT_EQ(files_below(folder), std::vector<std::string>{"mend.db"});
  // A command that writes says it cannot, and why.
  EXPECT_EQ(as_unprivileged([&]() -> std::string {
              auto repo = Repository::open(file, Repository::Open::existing);
              if (repo) return "a read-only file was opened to write";
              return repo.error().message.find("mend.db: cannot be written (the file, or its folder") ==
                             std::string::npos
                         ? repo.error().message
                         : "";
            }),
            0);
  ::chmod(folder.c_str(), 0755);
}

TEST(RepositoryOpen, AnotherProgramsSqliteFileIsLeftByteForByte) {
  TempDir dir;
  const auto rollback = dir.path / "notes.db", wal = dir.path / "wal.db", tagged = dir.path / "tagged.db";
  ASSERT_EQ(sql_exec(rollback, "CREATE TABLE notes (x); INSERT INTO notes VALUES ('keep me')"), "");
  ASSERT_EQ(sql_exec(wal, "PRAGMA journal_mode = WAL; CREATE TABLE t (x); INSERT INTO t VALUES (1)"), "");
  ASSERT_EQ(sql_exec(tagged, "PRAGMA application_id = 42; CREATE TABLE t (x)"), "");
  for (const auto& file : {rollback, wal, tagged}) {
    const Snapshot before = snapshot(file);
    for (auto mode : all_modes) {
      auto repo = Repository::open(file, mode);
      ASSERT_FALSE(repo) << file;
      EXPECT_EQ(repo.error().kind, model::ErrorKind::unreadable);
      EXPECT_NE(repo.error().message.find(file.string() + ": is an SQLite file of another program"), std::string::npos)
          << repo.error().message;
      EXPECT_TRUE(snapshot(file) == before) << file << ": changed, or files appeared beside it: "
                                            << testing::PrintToString(files_below(dir.path));
    }
  }
  EXPECT_EQ(sql_value(rollback, "PRAGMA journal_mode"), "delete");
}

TEST(RepositoryOpen, DevicesFifosAndFoldersAreRefusedWithNothingCreated) {
  TempDir dir;
  const auto fifo = dir.path / "pipe", folder = dir.path / "folder";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::filesystem::create_directory(folder);
  const bool had_journal = std::filesystem::exists("/dev/null-journal");
  const auto before = files_below(dir.path);
  const std::vector<std::pair<std::filesystem::path, std::string>> cases{
      {"/dev/null", "is a character device"}, {"/dev/zero", "is a character device"},
      {fifo, "is a FIFO (named pipe)"}, {folder, "is a directory"}};
  for (const auto& [file, kind] : cases)
    for (auto mode : all_modes) {
      auto repo = Repository::open(file, mode);
      ASSERT_FALSE(repo) << file;
      EXPECT_NE(repo.error().message.find(file.string() + ": " + kind + ", not a repository file"), std::string::npos)
          << repo.error().message;
    }
  EXPECT_EQ(files_below(dir.path), before);
  if (!had_journal) EXPECT_FALSE(std::filesystem::exists("/dev/null-journal"));
}

TEST(RepositoryOpen, AnEmptyFileIsRefusedEvenByCommandsThatCreate) {
  TempDir dir;
  const auto file = dir.file("mend.db", "");
  for (auto mode : all_modes) {
    auto repo = Repository::open(file, mode);
    ASSERT_FALSE(repo);
    EXPECT_NE(repo.error().message.find("is not a mend repository (an empty file"), std::string::npos)
        << repo.error().message;
    EXPECT_NE(repo.error().message.find("delete it to start a new repository there"), std::string::npos);
  }
  EXPECT_EQ(std::filesystem::file_size(file), 0u);
  EXPECT_EQ(files_below(dir.path), std::vector<std::string>{"mend.db"});
}

TEST(RepositoryOpen, AnSqliteDatabaseWithoutTablesIsMadeARepositoryOnlyByCreating) {
  TempDir dir;
  const auto file = dir.path / "blank.db";
  ASSERT_EQ(sql_exec(file, "CREATE TABLE t (x); DROP TABLE t"), "");
  for (auto mode : {Repository::Open::read, Repository::Open::existing}) {
    auto repo = Repository::open(file, mode);
    ASSERT_FALSE(repo);
    EXPECT_NE(repo.error().message.find("is an empty SQLite database, not yet a mend repository"), std::string::npos)
        << repo.error().message;
  }
  auto repo = Repository::open(file, Repository::Open::create);
  ASSERT_TRUE(repo) << repo.error().str();
  EXPECT_EQ(sql_value(file, "PRAGMA user_version"), std::to_string(Repository::schema_version));
}

TEST(RepositoryOpen, AReviewsTextsAreCheckedBeforeTheyAreStored) {
  TempDir dir;
  auto repo = open_repo(dir.path / "mend.db");
  auto id = repo.propose(proposal(screw_missing));
  ASSERT_TRUE(id) << id.error().str();
  const std::vector<std::pair<repository::Review, std::string>> refused{
      {{"car\xffol", "fine", {}}, "the reviewer is not UTF-8 (byte 0xff at byte offset 3)"},
      {{"carol\nmallory", "fine", {}}, "the reviewer holds the control character U+000A at byte offset 5"},
      {{"carol", "ok \x1b[31m", {}}, "the reason holds the control character U+001B at byte offset 3"},
      {{"carol", "\xc3", {}}, "the reason is not UTF-8 (byte 0xc3 at byte offset 0)"},
      {{"carol", std::string(2001, 'x'), {}}, "the reason is 2001 bytes long, more than the limit of 2000"},
      {{std::string(257, 'c'), "fine", {}}, "the reviewer is 257 bytes long, more than the limit of 256"}};
  for (const auto& [review, message] : refused) {
    auto approved = repo.approve(*id, {review, &example_screw_cell(), {}});
    ASSERT_FALSE(approved) << message;
    EXPECT_EQ(approved.error().kind, model::ErrorKind::invalid);
    EXPECT_NE(approved.error().message.find(message), std::string::npos) << approved.error().message;
    auto rejected = repo.reject(*id, review);
    ASSERT_FALSE(rejected) << message;
    EXPECT_NE(rejected.error().message.find(message), std::string::npos) << rejected.error().message;
  }
  EXPECT_EQ(repo.get(*id)->status, Status::proposed) << "nothing was stored";
  auto p = proposal(r2_down);
  p.cell = "screw\x7f" "cell";
  auto stored = repo.propose(p);
  ASSERT_FALSE(stored);
  EXPECT_NE(stored.error().message.find("the cell name holds the control character U+007F at byte offset 5"),
            std::string::npos)
      << stored.error().message;
}

TEST(RepositoryOpen, UnusualButValidTextsSurviveAnExportAndItsImport) {
  TempDir dir;
  auto repo = open_repo(dir.path / "mend.db");
  auto id = repo.propose(proposal(screw_missing));
  ASSERT_TRUE(id) << id.error().str();
  const std::string reviewer = "Zoë \"Z\" O'Brien \\ 李\t✓";
  const std::string reason = "first line\nsecond\twith a tab — ✓ 🚀 \"quoted\" \\n is not a break\n" +
                             std::string(1900, 'y');
  ASSERT_TRUE(repo.approve(*id, approval(reviewer, reason)));
  auto entries = repo.list();
  ASSERT_TRUE(entries);
  const auto exported = dir.file("export.py", repository::write_procedure_file(*entries));
  auto read = repository::read_procedure_file(exported.string());
  ASSERT_TRUE(read) << read.error().str();
  ASSERT_EQ(read->size(), 1u);
  EXPECT_EQ(read->front().procedure, parsed(screw_missing));
  EXPECT_EQ(read->front().cell, "screw_cell");
}

TEST(RepositoryOpen, TheTerminalReviewerAsksAgainForAReasonTheRepositoryWouldRefuse) {
  std::istringstream in("the arm\xff hits\nthe arm hits the fixture\n");
  std::ostringstream out;
  const generate::Candidate candidate{.procedure = parsed(screw_missing), .code = screw_missing};
  const auto verdict = execute::terminal_reviewer(in, out, "alice")(candidate, parsed(screw_missing).contingency);
  EXPECT_FALSE(verdict.approve);
  EXPECT_EQ(verdict.reason, "the arm hits the fixture");
  EXPECT_NE(out.str().find("that reason is not UTF-8 (byte 0xff at byte offset 7): type it again"), std::string::npos)
      << out.str();
}
