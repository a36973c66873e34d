// Where an entry came from, typed from the generator to the stored row: the instruction reader's procedures
// are stored as `instruction`, and files of schema version 4, which stored them as `human`, are migrated.
#include "repository_fixtures.hpp"

#include <mend/generate/case_based.hpp>
#include <mend/generate/instruction.hpp>
#include <mend/generate/llm_generator.hpp>

namespace mend {
namespace {

using namespace test::repo;

TEST(EntrySource, EachGeneratorSaysItsSourceAndTheRepositoryStoresIt) {
  EXPECT_EQ(generate::InstructionReader().source(), generate::Source::instruction);
  EXPECT_EQ(generate::InstructionReader().name(), "instruction");
  EXPECT_EQ(generate::CaseBasedGenerator().name(), "case-based");
  EXPECT_EQ(generate::source_of(generate::LlmFormat::tree), generate::Source::llm_tree);
  for (auto g : {generate::Source::case_based, generate::Source::llm_code, generate::Source::llm_tree,
                 generate::Source::llm_language, generate::Source::instruction}) {
    const auto stored = repository::source_of(g);
    EXPECT_EQ(repository::to_string(stored), generate::to_string(g)) << "one word for one source";
    EXPECT_EQ(repository::parse_source(repository::to_string(stored)), stored);
  }
  test::TempDir dir;
  auto repo = open_repo(dir.path / "mend.db");
  const auto id = *repo.propose(proposal(screw_missing, repository::Source::instruction));
  EXPECT_EQ(repo.get(id)->source, repository::Source::instruction);
}

// A version 4 file: what this mend writes, with version 4's check on the source and its number.
void make_version_four(const std::filesystem::path& file) {
  ASSERT_EQ(sql_exec(file, "PRAGMA writable_schema = ON; "
                           "UPDATE sqlite_schema SET sql = replace(sql, ', ''instruction'')', ')') "
                           "WHERE type = 'table' AND name = 'procedures'; "
                           "PRAGMA writable_schema = OFF; PRAGMA user_version = 4"),
            "");
  ASSERT_EQ(sql_value(file, "SELECT instr(sql, 'instruction') FROM sqlite_schema WHERE name = 'procedures'"), "0");
}

TEST(EntrySource, TheMigrationGivesTheInstructionReadersEntriesTheirSourceAndKeepsEverythingElse) {
  test::TempDir dir;
  const auto file = dir.path / "old.db";
  repository::EntryId read = 0, person = 0;
  {
    auto repo = open_repo(file);
    // As version 4 stored them: the reader's procedure as `human`, with its attempt; a person's import.
    const model::Attempt attempt{.generator = "instruction", .prompt = "r1 moves away (10 s)",
                                 .outcome = model::AttemptOutcome::valid};
    read = *repo.propose(proposal(screw_missing, repository::Source::human), {attempt});
    person = *repo.propose(proposal(r2_down, repository::Source::human));
    ASSERT_TRUE(repo.approve(read, approval("alice", "read and checked")));
    ASSERT_TRUE(repo.approve(person, approval()));
  }
  make_version_four(file);
  const std::string kept = "SELECT group_concat(id || code || status || reviewer || reason || reviewed_at, '|') "
                           "FROM procedures";
  const std::string before = sql_value(file, kept);

  auto repo = open_repo(file);
  EXPECT_EQ(sql_value(file, "PRAGMA user_version"), "5");
  EXPECT_EQ(repo.get(read)->source, repository::Source::instruction);
  EXPECT_EQ(repo.get(person)->source, repository::Source::human) << "a person's entry stays a person's";
  EXPECT_EQ(sql_value(file, kept), before) << "code, status and reviews are as they were";
  EXPECT_EQ(sql_value(file, "PRAGMA integrity_check"), "ok");
  // The widened check admits the new source and still refuses unknown words; reviewed rows stay protected.
  EXPECT_TRUE(repo.propose(proposal(collision, repository::Source::instruction)));
  EXPECT_NE(sql_exec(file, "UPDATE procedures SET source = 'oracle' WHERE status = 'proposed'"), "");
  EXPECT_NE(sql_exec(file, "UPDATE procedures SET source = 'human' WHERE id = " + std::to_string(read)), "");
}

}  // namespace
}  // namespace mend
