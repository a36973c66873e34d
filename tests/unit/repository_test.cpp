// The procedure repository: storing, reviewing, editing, attempts, retrieval, files, and migration of an older
// schema (docs/repository.md).
#include "repository_fixtures.hpp"

#include <mend/repository/examples.hpp>
#include <mend/repository/files.hpp>

#include <map>

using namespace mend;
using namespace mend::test;
using namespace mend::test::repo;
using repository::Repository;
using repository::Status;


TEST(Repository, SourceAndStatusWords) {
  for (auto s : {repository::Source::seed, repository::Source::case_based, repository::Source::llm_code,
                 repository::Source::llm_tree, repository::Source::llm_language, repository::Source::human})
    EXPECT_EQ(repository::parse_source(repository::to_string(s)), s);
  EXPECT_EQ(repository::to_string(repository::Source::case_based), "case-based");
  EXPECT_EQ(repository::parse_status("approved"), Status::approved);
  EXPECT_FALSE(repository::parse_status("accepted"));
}

TEST(Repository, CreatesAWalFileAtTheCurrentSchema) {
  test::TempDir dir;
  const auto file = dir.path / "mend.db";
  { auto repo = open_repo(file); }
  EXPECT_EQ(sql_value(file, "PRAGMA journal_mode"), "wal");
  EXPECT_EQ(sql_value(file, "PRAGMA user_version"), std::to_string(Repository::schema_version));
  EXPECT_EQ(sql_value(file, "PRAGMA application_id"), std::to_string(0x6d656e64));
  // Opening again changes nothing.
  { auto repo = open_repo(file); }
  EXPECT_EQ(sql_value(file, "PRAGMA user_version"), std::to_string(Repository::schema_version));
}

TEST(Repository, ExistingModeDoesNotCreateAFile) {
  test::TempDir dir;
  auto repo = Repository::open(dir.path / "typo.db", Repository::Open::existing);
  ASSERT_FALSE(repo);
  EXPECT_EQ(repo.error().kind, model::ErrorKind::unreadable);
  EXPECT_NE(repo.error().message.find("typo.db: no repository here"), std::string::npos) << repo.error().message;
  EXPECT_FALSE(std::filesystem::exists(dir.path / "typo.db"));
}

TEST(Repository, RefusesFilesThatAreNotMendRepositories) {
  test::TempDir dir;
  auto text = dir.file("notes.db", "just some text, long enough to be a header of something\n");
  auto r = Repository::open(text);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().kind, model::ErrorKind::unreadable);
  EXPECT_NE(r.error().message.find("notes.db"), std::string::npos) << r.error().message;
  EXPECT_EQ(test::read_file(text), "just some text, long enough to be a header of something\n");  // untouched

  const auto other = dir.path / "other.db";
  ASSERT_EQ(sql_exec(other, "CREATE TABLE t (x); INSERT INTO t VALUES (1)"), "");
  r = Repository::open(other);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("another program"), std::string::npos) << r.error().message;
  EXPECT_EQ(sql_value(other, "SELECT count(*) FROM t"), "1");

  const auto newer = dir.path / "newer.db";
  { auto repo = open_repo(newer); }
  ASSERT_EQ(sql_exec(newer, "PRAGMA user_version = 99"), "");
  r = Repository::open(newer);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("schema version 99"), std::string::npos) << r.error().message;
}

TEST(Repository, ProposeStoresTheCanonicalCodeAndTheContingency) {
  test::TempDir dir;
  auto repo = open_repo(dir.path / "mend.db");
  auto id = repo.propose(proposal(screw_missing, repository::Source::llm_code));
  ASSERT_TRUE(id) << id.error().str();
  auto e = repo.get(*id);
  ASSERT_TRUE(e) << e.error().str();
  EXPECT_EQ(e->status, Status::proposed);
  EXPECT_EQ(e->source, repository::Source::llm_code);
  EXPECT_EQ(e->cell, "screw_cell");
  EXPECT_EQ(e->procedure, parsed(screw_missing));
  EXPECT_EQ(e->code, procedure::print_code({parsed(screw_missing)}));
  EXPECT_EQ(e->procedure.contingency.part, "screw1");
  EXPECT_FALSE(e->review);
  EXPECT_FALSE(e->created.empty());
  EXPECT_EQ(sql_value(dir.path / "mend.db", "SELECT failed || '/' || category FROM procedures"), "insert_screw1/part");
}

TEST(Repository, SignalsComeFromTheCell) {
  const auto& cell = example_screw_cell();
  EXPECT_EQ(repository::signals(parsed(r2_down).contingency, cell), (repository::Signals{"robot", "A"}));
  // No agent: the station of an agent able to do the failed task.
  EXPECT_EQ(repository::signals(parsed(screw_missing).contingency, cell), (repository::Signals{"", "A"}));
  EXPECT_EQ(repository::signals({}, cell), repository::Signals{});
}

TEST(Repository, ApprovalValidatesAgainstTheCellAndRecordsTheReview) {
  test::TempDir dir;
  auto repo = open_repo(dir.path / "mend.db");
  auto id = *repo.propose(proposal(screw_missing));
  auto warnings = repo.approve(id, approval());
  ASSERT_TRUE(warnings) << warnings.error().str();
  auto e = *repo.get(id);
  EXPECT_EQ(e.status, Status::approved);
  ASSERT_TRUE(e.review);
  EXPECT_EQ(e.review->reviewer, "alice");
  EXPECT_EQ(e.review->reason, "checked on the cell");
  EXPECT_EQ(e.review->time.size(), std::string("2026-01-01T00:00:00.000Z").size()) << e.review->time;
  // Twice is refused, and says why.
  auto again = repo.approve(id, approval("bob"));
  ASSERT_FALSE(again);
  EXPECT_EQ(again.error().kind, model::ErrorKind::invalid);
  EXPECT_NE(again.error().message.find("is approved (by alice at"), std::string::npos) << again.error().message;
  EXPECT_EQ(repo.get(id)->review->reviewer, "alice");
}

TEST(Repository, AnInvalidProcedureIsNeverApproved) {
  test::TempDir dir;
  auto repo = open_repo(dir.path / "mend.db");
  std::string bad = screw_missing;
  bad.replace(bad.find("agent='H'"), 9, "agent='r9'");
  auto id = *repo.propose(proposal(bad));
  auto refused = repo.approve(id, approval());
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().kind, model::ErrorKind::invalid);
  EXPECT_TRUE(refused.error().details.has_errors());
  bool unknown_agent = false;
  for (const auto& d : refused.error().details.items) unknown_agent = unknown_agent || d.code == "unknown-agent";
  EXPECT_TRUE(unknown_agent) << refused.error().details.str();
  EXPECT_EQ(repo.get(id)->status, Status::proposed);

  // Against another cell, or without a reviewer or a cell: refused before anything is checked.
  model::Cell other = example_screw_cell();
  other.name = "another_cell";
  auto good = *repo.propose(proposal(screw_missing));
  auto wrong_cell = repo.approve(good, {{"alice", "", {}}, &other, {}});
  ASSERT_FALSE(wrong_cell);
  EXPECT_NE(wrong_cell.error().message.find("written for cell 'screw_cell', not 'another_cell'"), std::string::npos);
  EXPECT_FALSE(repo.approve(good, {{"", "", {}}, &example_screw_cell(), {}}));
  EXPECT_FALSE(repo.approve(good, {{"alice", "", {}}, nullptr, {}}));
  EXPECT_EQ(repo.get(good)->status, Status::proposed);
}

TEST(Repository, RejectionNeedsAReasonAndIsFinal) {
  test::TempDir dir;
  auto repo = open_repo(dir.path / "mend.db");
  auto id = *repo.propose(proposal(collision));
  EXPECT_FALSE(repo.reject(id, {"bob", "", {}}));
  ASSERT_TRUE(repo.reject(id, {"bob", "the arm must stop first", {}}));
  auto e = *repo.get(id);
  EXPECT_EQ(e.status, Status::rejected);
  EXPECT_EQ(e.review->reason, "the arm must stop first");
  auto approve = repo.approve(id, approval());
  ASSERT_FALSE(approve);
  EXPECT_NE(approve.error().message.find("mend review edit"), std::string::npos) << approve.error().message;
  EXPECT_EQ(repo.get(id)->status, Status::rejected);
}

TEST(Repository, AnEditIsANewProposalAndItsApprovalSupersedesTheOld) {
  test::TempDir dir;
  auto repo = open_repo(dir.path / "mend.db");
  auto first = *repo.propose(proposal(collision));
  ASSERT_TRUE(repo.approve(first, approval()));
  const std::string original_code = repo.get(first)->code;

  std::string longer = collision;
  longer.replace(longer.find("duration=4"), 10, "duration=7");
  auto edit = proposal(longer);
  edit.edits = first;
  auto second = repo.propose(edit);
  ASSERT_TRUE(second) << second.error().str();
  EXPECT_EQ(repo.get(first)->status, Status::approved);  // still the approved one until the edit is approved
  EXPECT_EQ(repo.get(*second)->edits, first);
  ASSERT_TRUE(repo.approve(*second, approval("bob", "slower retreat")));
  auto old = *repo.get(first);
  EXPECT_EQ(old.status, Status::superseded);
  EXPECT_EQ(old.superseded_by, *second);
  EXPECT_EQ(old.code, original_code);              // kept as it was
  EXPECT_EQ(old.review->reviewer, "alice");         // with its approval
  EXPECT_EQ(repo.get(*second)->status, Status::approved);

  // A second edit of the superseded entry is refused: edit the current one.
  auto stale = proposal(collision);
  stale.edits = first;
  auto refused = repo.propose(stale);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("superseded by entry " + std::to_string(*second)), std::string::npos);
}

TEST(Repository, TheFileItselfRefusesToLoseApprovedWork) {
  test::TempDir dir;
  const auto file = dir.path / "mend.db";
  long long id = 0;
  {
    auto repo = open_repo(file);
    id = *repo.propose(proposal(screw_missing));
    ASSERT_TRUE(repo.approve(id, approval()));
  }
  const std::string where = " WHERE id = " + std::to_string(id);
  EXPECT_NE(sql_exec(file, "DELETE FROM procedures" + where), "");
  EXPECT_NE(sql_exec(file, "UPDATE procedures SET code = 'def x():\n    pass\n'" + where), "");
  EXPECT_NE(sql_exec(file, "UPDATE procedures SET status = 'proposed'" + where), "");
  EXPECT_NE(sql_exec(file, "UPDATE procedures SET reviewer = 'mallory'" + where), "");
  auto repo = open_repo(file);
  auto e = *repo.get(id);
  EXPECT_EQ(e.status, Status::approved);
  EXPECT_EQ(e.procedure, parsed(screw_missing));
  EXPECT_EQ(e.review->reviewer, "alice");
}

TEST(Repository, AttemptsAreKeptWithTheirProposalOrAlone) {
  test::TempDir dir;
  auto repo = open_repo(dir.path / "mend.db");
  model::Attempt invalid{.generator = "llm-code",
                         .model = "qwen2.5-coder",
                         .prompt = "def recovery_screw_missing():",
                         .raw_answer = "toolset.add_node(planning_node, 'x', 'atomic', agent='r9', duration=3)",
                         .tokens = {812, 64, 876},
                         .latency_s = 1.25,
                         .validation = "1:1: error: unknown agent 'r9'",
                         .repair_round = 0,
                         .outcome = model::AttemptOutcome::invalid};
  model::Attempt repaired = invalid;
  repaired.repair_round = 1;
  repaired.validation.clear();
  repaired.outcome = model::AttemptOutcome::valid;
  repaired.tokens = {};  // the server reported no usage
  auto id = repo.propose(proposal(screw_missing, repository::Source::llm_code), {invalid, repaired});
  ASSERT_TRUE(id) << id.error().str();
  auto stored = repo.attempts(*id);
  ASSERT_TRUE(stored) << stored.error().str();
  ASSERT_EQ(stored->size(), 2u);
  EXPECT_EQ((*stored)[0].attempt, invalid);
  EXPECT_EQ((*stored)[1].attempt, repaired);
  EXPECT_EQ((*stored)[0].entry, *id);
  EXPECT_EQ((*stored)[0].contingency, parsed(screw_missing).contingency);
  EXPECT_FALSE((*stored)[1].attempt.tokens.prompt);

  model::Attempt timeout{.generator = "llm-code", .model = "m", .outcome = model::AttemptOutcome::failed,
                         .detail = "no answer within 30 s"};
  ASSERT_TRUE(repo.record_attempts("screw_cell", parsed(r2_down).contingency, {timeout}));
  EXPECT_EQ(sql_value(dir.path / "mend.db", "SELECT count(*) FROM attempts WHERE procedure IS NULL"), "1");
  EXPECT_NE(sql_exec(dir.path / "mend.db", "DELETE FROM attempts"), "");
}

TEST(Repository, ATransactionKeepsAllOrNothing) {
  test::TempDir dir;
  auto repo = open_repo(dir.path / "mend.db");
  auto failed = repo.transaction([&]() -> std::expected<void, model::Error> {
    if (auto id = repo.propose(proposal(screw_missing)); !id) return std::unexpected(id.error());
    if (auto id = repo.propose(proposal(collision)); !id) return std::unexpected(id.error());
    return std::unexpected(model::Error{"the third one was bad", {}, model::ErrorKind::invalid});
  });
  ASSERT_FALSE(failed);
  EXPECT_TRUE(repo.list()->empty());
  ASSERT_TRUE(repo.transaction([&]() -> std::expected<void, model::Error> {
    if (auto id = repo.propose(proposal(screw_missing)); !id) return std::unexpected(id.error());
    return {};
  }));
  EXPECT_EQ(repo.list()->size(), 1u);
}

TEST(Repository, SearchWordsSplitIds) {
  EXPECT_EQ(repository::search_words("stationG_fasten_upper_cover1"),
            (std::vector<std::string>{"station", "fasten", "upper", "cover"}));
  EXPECT_EQ(repository::search_words("Oil drips, from the engine's gasket."),
            (std::vector<std::string>{"oil", "drips", "engine", "gasket"}));
  EXPECT_EQ(repository::search_words("A_pick_frame"), (std::vector<std::string>{"pick", "frame"}));
  EXPECT_TRUE(repository::search_words("").empty());
}

TEST(Repository, SearchFindsTheMostSimilarApprovedProcedures) {
  test::TempDir dir;
  auto repo = open_repo(dir.path / "mend.db");
  std::map<std::string, long long> ids;
  for (const auto* code : {&screw_missing, &r2_down, &collision}) {
    auto id = *repo.propose(proposal(*code, repository::Source::seed));
    ASSERT_TRUE(repo.approve(id, approval()));
    ids[parsed(*code).name] = id;
  }
  auto unreviewed = *repo.propose(proposal(screw_missing));  // proposed: never retrieved

  model::Contingency c{.name = "screw not found",
                       .category = model::Category::part,
                       .failed = "insert_screw1",
                       .part = "screw1",
                       .description = "the feeder is empty"};
  auto found = repo.search({c, "screw_cell", repository::signals(c, example_screw_cell()), 2});
  ASSERT_TRUE(found) << found.error().str();
  ASSERT_EQ(found->size(), 2u);
  EXPECT_EQ(found->front().entry.id, ids["recovery_screw_missing"]);
  EXPECT_DOUBLE_EQ(found->front().text, 1.0);
  EXPECT_TRUE(found->front().same_category);
  EXPECT_TRUE(found->front().same_cell);
  EXPECT_EQ(found->front().shared_words, (std::vector<std::string>{"screw", "feeder", "insert"}));
  EXPECT_GT(found->front().score, (*found)[1].score);
  for (const auto& m : *found) EXPECT_NE(m.entry.id, unreviewed);

  // An agent contingency: the agent procedure comes first, by its words and its signals.
  model::Contingency down{.name = "r2 does not respond", .category = model::Category::agent, .agent = "r2"};
  found = repo.search({down, "screw_cell", repository::signals(down, example_screw_cell()), 3});
  ASSERT_TRUE(found);
  ASSERT_FALSE(found->empty());
  EXPECT_EQ(found->front().entry.id, ids["recovery_r2_down"]);
  EXPECT_TRUE(found->front().same_agent_kind);
  EXPECT_TRUE(found->front().same_station);

  // Nothing in common: nothing found.
  model::Contingency unrelated{.name = "power outage", .category = model::Category::misc};
  found = repo.search({unrelated, "another_cell", {}, 3});
  ASSERT_TRUE(found);
  EXPECT_TRUE(found->empty());
}

TEST(Repository, FilesCarryCellAndSourceAndReadAsProcedureFiles) {
  test::TempDir dir;
  auto repo = open_repo(dir.path / "mend.db");
  auto id = *repo.propose(proposal(r2_down, repository::Source::seed));
  ASSERT_TRUE(repo.approve(id, approval("alice", "line one\nline \"two\"")));
  const std::string text = repository::write_procedure_file({*repo.get(id)});
  EXPECT_NE(text.find("# repository.status: approved\n"), std::string::npos) << text;
  EXPECT_NE(text.find("# repository.reason: \"line one\\nline \\\"two\\\"\"\n"), std::string::npos) << text;
  const auto file = dir.file("export.py", text);
  // The procedure module reads it as it is.
  auto plain = procedure::parse_code(text);
  ASSERT_TRUE(plain) << plain.error().str();
  EXPECT_EQ(plain->front(), parsed(r2_down));
  auto read = repository::read_procedure_file(file.string());
  ASSERT_TRUE(read) << read.error().str();
  ASSERT_EQ(read->size(), 1u);
  EXPECT_EQ(read->front().procedure, parsed(r2_down));
  EXPECT_EQ(read->front().cell, "screw_cell");
  EXPECT_EQ(read->front().source, repository::Source::seed);

  // Two functions, the header lines of each before its def; a bad source word is located.
  auto two = dir.file("two.py", "# repository.cell: screw_cell\n" + screw_missing + "\n# repository.source: llm-tree\n" +
                                    collision);
  read = repository::read_procedure_file(two.string());
  ASSERT_TRUE(read) << read.error().str();
  ASSERT_EQ(read->size(), 2u);
  EXPECT_EQ((*read)[0].cell, "screw_cell");
  EXPECT_FALSE((*read)[0].source);
  EXPECT_EQ((*read)[1].cell, "");
  EXPECT_EQ((*read)[1].source, repository::Source::llm_tree);
  auto bad = dir.file("bad.py", "\n# repository.source: robot\n" + screw_missing);
  read = repository::read_procedure_file(bad.string());
  ASSERT_FALSE(read);
  EXPECT_NE(read.error().message.find("bad.py:2: unknown source 'robot'"), std::string::npos) << read.error().message;
}

// A file written by the first schema (no attempts, no search index) is migrated on opening: its approved
// procedure stays approved and becomes searchable.
TEST(Repository, MigratesAVersionOneFile) {
  test::TempDir dir;
  const auto file = dir.path / "v1.db";
  write_version_one(file, {"(7, 'screw_cell', 'recovery_screw_missing', " + sql_text(procedure::print_code({parsed(screw_missing)})) +
                           ", 'screw missing from the feeder', 'part', 'insert_screw1', '', 'screw1', '', 'seed', "
                           "'approved', 'carol', 'seed set', '2025-06-01T10:00:00.000Z', NULL, NULL, "
                           "'2025-06-01T09:00:00.000Z')"});
  auto repo = open_repo(file);
  EXPECT_EQ(sql_value(file, "PRAGMA user_version"), std::to_string(repository::Repository::schema_version));
  auto e = repo.get(7);
  ASSERT_TRUE(e) << e.error().str();
  EXPECT_EQ(e->status, Status::approved);
  EXPECT_EQ(e->review->reviewer, "carol");
  EXPECT_EQ(e->review->time, "2025-06-01T10:00:00.000Z");
  EXPECT_EQ(e->procedure, parsed(screw_missing));
  EXPECT_EQ(e->signals, repository::Signals{});  // version 1 did not know them
  model::Contingency c{.name = "screw not found", .failed = "insert_screw1"};
  auto found = repo.search({c, "screw_cell", {}, 3});
  ASSERT_TRUE(found) << found.error().str();
  ASSERT_EQ(found->size(), 1u);
  EXPECT_EQ(found->front().entry.id, 7);
  EXPECT_GT(found->front().text, 0);
  // Version 2 works on the migrated file: a new proposal gets the next id, with its attempts.
  auto id = repo.propose(proposal(collision), {model::Attempt{.generator = "case-based", .outcome = model::AttemptOutcome::valid}});
  ASSERT_TRUE(id) << id.error().str();
  EXPECT_EQ(*id, 8);
  EXPECT_EQ(repo.attempts(*id)->size(), 1u);
}

TEST(Repository, EntriesBecomeExamplesAndExamplesProposals) {
  test::TempDir dir;
  auto repo = open_repo(dir.path / "mend.db");
  auto id = *repo.propose(proposal(r2_down, repository::Source::seed));
  ASSERT_TRUE(repo.approve(id, approval()));
  model::Contingency c{.name = "r2 stopped", .category = model::Category::agent, .agent = "r2"};
  auto found = repo.search({c, "screw_cell", repository::signals(c, example_screw_cell()), 3});
  ASSERT_TRUE(found);
  const auto examples = repository::to_examples(*found);
  ASSERT_EQ(examples.size(), 1u);
  const auto& e = examples.front();
  EXPECT_EQ(e.id, "entry " + std::to_string(id));
  EXPECT_EQ(e.cell, "screw_cell");
  EXPECT_EQ(e.source, "seed");
  EXPECT_EQ(e.contingency, parsed(r2_down).contingency);
  auto back = generate::parse_example(e);
  ASSERT_TRUE(back) << back.error().str();
  EXPECT_EQ(*back, parsed(r2_down));

  // A generated example is stored as a proposal of its source.
  auto generated = generate::make_example(parsed(collision), "screw_cell", "case-based", "candidate 1");
  auto p = repository::to_proposal(generated, {"robot", "A"});
  ASSERT_TRUE(p) << p.error().str();
  EXPECT_EQ(p->source, repository::Source::case_based);
  EXPECT_EQ(p->procedure, parsed(collision));
  EXPECT_EQ(p->cell, "screw_cell");
  generated.source = "oracle";
  auto refused = repository::to_proposal(generated, {});
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("candidate 1: unknown source 'oracle'"), std::string::npos);
}
