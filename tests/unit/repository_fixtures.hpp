#pragma once
// Shared by the repository tests: the example cell, procedures on it, and SQL run on the file directly.
#include "test_support.hpp"

#include <mend/io/cell_io.hpp>
#include <mend/procedure/syntax.hpp>
#include <mend/repository/repository.hpp>

#include <sqlite3.h>

#include <stdexcept>
#include <string>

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

}  // namespace mend::test::repo
