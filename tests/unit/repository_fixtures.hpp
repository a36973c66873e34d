#pragma once
// Shared by the repository tests: the example cell, procedures on it, and SQL run on the file directly.
#include "test_support.hpp"

#include <mend/io/cell_io.hpp>
#include <mend/procedure/syntax.hpp>
#include <mend/repository/examples.hpp>
#include <mend/repository/files.hpp>
#include <mend/repository/repository.hpp>

#include <sqlite3.h>

#include <stdexcept>
#include <string>
#include <vector>

// A namespace of their own: other suites' fixtures use the same short names.
namespace mend::test::repo {

inline model::Cell example_cell(const std::string& relative) {
  auto loaded = io::load_cell(test::source_dir() / "examples" / relative);
  EXPECT_TRUE(loaded) << (loaded ? "" : loaded.error().str());
  return loaded ? loaded->cell : model::Cell{};
}
inline const model::Cell& example_screw_cell() {
  static const model::Cell cell = example_cell("procedures/screw_cell.yaml");
  return cell;
}

inline procedure::Procedure parsed(const std::string& code) {
  auto p = procedure::parse_code(code);
  EXPECT_TRUE(p) << (p ? "" : p.error().str());
  return p ? p->front() : procedure::Procedure{};
}

inline const std::string screw_missing =
    "# contingency.name: \"screw missing from the feeder\"\n"
    "# contingency.category: part\n"
    "# contingency.failed: \"insert_screw1\"\n"
    "# contingency.part: \"screw1\"\n"
    "def recovery_screw_missing():\n"
    "    toolset.add_node(planning_node, 'recovery-refill_feeder', 'atomic', agent='H', duration=15)\n";
inline const std::string r2_down =
    "# contingency.name: \"r2 motor fault\"\n"
    "# contingency.category: agent\n"
    "# contingency.agent: \"r2\"\n"
    "# contingency.failed: \"screw_screw1\"\n"
    "def recovery_r2_down():\n"
    "    toolset.set_agent_state('r2', 'unavailable')\n"
    "    toolset.add_agent_model('screw_screw1', 'H', 12)\n";
inline const std::string collision =
    "# contingency.name: \"cover collides with the fixture\"\n"
    "# contingency.category: motion\n"
    "# contingency.failed: \"place_cover\"\n"
    "# contingency.agent: \"r1\"\n"
    "def recovery_cover_collision():\n"
    "    toolset.add_node(planning_node, 'recovery-move_away', 'atomic', agent='r1', duration=4)\n"
    "    toolset.add_node(planning_node, 'recovery-inspect_cover', 'atomic', agent='H', duration=6)\n";

inline repository::Proposal proposal(const std::string& code, repository::Source source = repository::Source::human) {
  auto p = parsed(code);
  return {p, "screw_cell", source, repository::signals(p.contingency, example_screw_cell()), {}};
}

inline repository::Approval approval(std::string reviewer = "alice", std::string reason = "checked on the cell") {
  return {{std::move(reviewer), std::move(reason), {}}, &example_screw_cell(), {}};
}

inline repository::Repository open_repo(const std::filesystem::path& file) {
  auto repo = repository::Repository::open(file);
  if (!repo) throw std::runtime_error(repo.error().str());
  return std::move(*repo);
}

// The example ATV cell.
inline const model::Cell& example_atv_cell() {
  static const model::Cell cell = example_cell("cells/atv.yaml");
  return cell;
}

// A repository with the project's seed set for the ATV cell, approved.
struct SeededAtvRepository {
  test::TempDir dir;
  std::filesystem::path file = dir.path / "mend.db";
  repository::Repository repo = open_repo(file);
  SeededAtvRepository() {
    for (const auto& entry : std::filesystem::directory_iterator(test::source_dir() / "examples/repository")) {
      if (!entry.path().filename().string().starts_with("atv_")) continue;
      auto read = repository::read_procedure_file(entry.path().string());
      if (!read) throw std::runtime_error(read.error().str());
      for (const auto& f : *read) {
        const model::Cell& atv = example_atv_cell();
        auto id = repo.propose(
            {f.procedure, f.cell, repository::Source::seed, repository::signals(f.procedure.contingency, atv), {}});
        if (!id) throw std::runtime_error(id.error().str());
        auto ok = repo.approve(*id, {{"lead", "seed", {}}, &atv, {}});
        if (!ok) throw std::runtime_error(ok.error().str());
      }
    }
  }
};

// One value of a query on the file, read with SQLite directly (not through the repository).
inline std::string sql_value(const std::filesystem::path& file, const std::string& sql) {
  sqlite3* db = nullptr;
  sqlite3_open(file.c_str(), &db);
  sqlite3_stmt* s = nullptr;
  std::string out = "<error>";
  if (sqlite3_prepare_v2(db, sql.c_str(), -1, &s, nullptr) == SQLITE_OK && sqlite3_step(s) == SQLITE_ROW)
    out = sqlite3_column_text(s, 0) ? reinterpret_cast<const char*>(sqlite3_column_text(s, 0)) : "";
  sqlite3_finalize(s);
  sqlite3_close(db);
  return out;
}

// Runs statements on the file with SQLite directly; the error message, or "" when they ran.
inline std::string sql_exec(const std::filesystem::path& file, const std::string& sql) {
  sqlite3* db = nullptr;
  sqlite3_open(file.c_str(), &db);
  char* message = nullptr;
  std::string out;
  if (sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &message) != SQLITE_OK) out = message ? message : "error";
  sqlite3_free(message);
  sqlite3_close(db);
  return out;
}

// Text as an SQL string literal.
inline std::string sql_text(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

// A repository file as the first schema wrote it (no attempts, no search index, no simulated reviews), with
// these rows of `procedures`, each "(id, cell, name, code, contingency_name, category, failed, agent, part,
// description, source, status, reviewer, reason, reviewed_at, edits, superseded_by, created_at)".
inline void write_version_one(const std::filesystem::path& file, const std::vector<std::string>& rows) {
  const std::string v1 = R"sql(
CREATE TABLE procedures (
  id INTEGER PRIMARY KEY, cell TEXT NOT NULL, name TEXT NOT NULL, code TEXT NOT NULL,
  contingency_name TEXT NOT NULL,
  category TEXT CHECK (category IN ('agent', 'task', 'motion', 'part', 'misc')),
  failed TEXT NOT NULL, agent TEXT NOT NULL, part TEXT NOT NULL, description TEXT NOT NULL,
  source TEXT NOT NULL CHECK (source IN ('seed', 'case-based', 'llm-code', 'llm-tree', 'llm-language', 'human')),
  status TEXT NOT NULL CHECK (status IN ('proposed', 'approved', 'rejected', 'superseded')),
  reviewer TEXT, reason TEXT, reviewed_at TEXT,
  edits INTEGER REFERENCES procedures (id), superseded_by INTEGER REFERENCES procedures (id),
  created_at TEXT NOT NULL,
  CHECK (status NOT IN ('approved', 'rejected') OR (reviewer IS NOT NULL AND reviewed_at IS NOT NULL)));
CREATE INDEX procedures_by_status ON procedures (status, cell);
CREATE TRIGGER procedures_are_kept BEFORE DELETE ON procedures
BEGIN SELECT RAISE(ABORT, 'a stored procedure is never deleted'); END;
CREATE TRIGGER reviewed_procedures_stay BEFORE UPDATE OF
  cell, name, code, contingency_name, category, failed, agent, part, description, source, reviewer, reason,
  reviewed_at, edits, created_at ON procedures
WHEN old.status <> 'proposed'
BEGIN SELECT RAISE(ABORT, 'a reviewed procedure is never rewritten: store an edit as a new proposal'); END;
CREATE TRIGGER status_moves_forward BEFORE UPDATE OF status ON procedures
WHEN NOT (new.status = old.status
          OR (old.status = 'proposed' AND new.status IN ('approved', 'rejected', 'superseded'))
          OR (old.status = 'approved' AND new.status = 'superseded'))
BEGIN SELECT RAISE(ABORT, 'a review status only moves forward'); END;
PRAGMA application_id = 1835363940;
PRAGMA user_version = 1;
)sql";
  ASSERT_EQ(sql_exec(file, v1), "");
  for (const auto& row : rows) ASSERT_EQ(sql_exec(file, "INSERT INTO procedures VALUES " + row), "") << row;
}

}  // namespace mend::test::repo
