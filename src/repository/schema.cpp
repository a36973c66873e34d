#include "schema.hpp"

#include "inspect.hpp"

#include <mend/procedure/syntax.hpp>
#include <mend/repository/repository.hpp>

#include <array>

namespace mend::repository::detail {
namespace {

using model::ErrorKind;

// Version 1: procedures with their contingency, source and review. Nothing is ever deleted, approved rows
// are never rewritten, and a status only moves forward; the triggers hold that even against a buggy writer.
constexpr std::string_view version_1 = R"sql(
CREATE TABLE procedures (
  id INTEGER PRIMARY KEY,
  cell TEXT NOT NULL,
  name TEXT NOT NULL,
  code TEXT NOT NULL,
  contingency_name TEXT NOT NULL,
  category TEXT CHECK (category IN ('agent', 'task', 'motion', 'part', 'misc')),
  failed TEXT NOT NULL,
  agent TEXT NOT NULL,
  part TEXT NOT NULL,
  description TEXT NOT NULL,
  source TEXT NOT NULL CHECK (source IN ('seed', 'case-based', 'llm-code', 'llm-tree', 'llm-language', 'human')),
  status TEXT NOT NULL CHECK (status IN ('proposed', 'approved', 'rejected', 'superseded')),
  reviewer TEXT,
  reason TEXT,
  reviewed_at TEXT,
  edits INTEGER REFERENCES procedures (id),
  superseded_by INTEGER REFERENCES procedures (id),
  created_at TEXT NOT NULL,
  CHECK (status NOT IN ('approved', 'rejected') OR (reviewer IS NOT NULL AND reviewed_at IS NOT NULL))
);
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
)sql";

// Version 2: retrieval (the signals and a full-text index) and the generation attempts.
constexpr std::string_view version_2 = R"sql(
ALTER TABLE procedures ADD COLUMN agent_kind TEXT NOT NULL DEFAULT '';
ALTER TABLE procedures ADD COLUMN station TEXT NOT NULL DEFAULT '';
CREATE VIRTUAL TABLE procedure_words USING fts5 (name, description, failed, part, tokenize = 'porter unicode61');
CREATE TABLE attempts (
  id INTEGER PRIMARY KEY,
  procedure INTEGER REFERENCES procedures (id),
  cell TEXT NOT NULL,
  contingency_name TEXT NOT NULL,
  category TEXT,
  failed TEXT NOT NULL,
  agent TEXT NOT NULL,
  part TEXT NOT NULL,
  description TEXT NOT NULL,
  generator TEXT NOT NULL,
  model TEXT NOT NULL,
  prompt TEXT NOT NULL,
  raw_answer TEXT NOT NULL,
  prompt_tokens INTEGER,
  completion_tokens INTEGER,
  total_tokens INTEGER,
  latency_s REAL,
  validation TEXT NOT NULL,
  repair_round INTEGER NOT NULL,
  outcome TEXT NOT NULL
    CHECK (outcome IN ('valid', 'invalid', 'unparsable', 'truncated', 'failed', 'no-candidate')),
  detail TEXT NOT NULL,
  created_at TEXT NOT NULL
);
CREATE INDEX attempts_by_procedure ON attempts (procedure);
CREATE TRIGGER attempts_are_kept BEFORE DELETE ON attempts
BEGIN SELECT RAISE(ABORT, 'a generation attempt is never deleted'); END;
CREATE TRIGGER attempts_stay BEFORE UPDATE ON attempts
BEGIN SELECT RAISE(ABORT, 'a generation attempt is never rewritten'); END;
)sql";

// Version 3 adds the run log (docs/run.md): a run's inputs, then every event, plan and approval in the order
// they happened, so that a killed run resumes. A record is never rewritten or deleted.
constexpr std::string_view version_3 = R"sql(
CREATE TABLE runs (
  id INTEGER PRIMARY KEY,
  header TEXT NOT NULL,
  started_at TEXT NOT NULL,
  finished_at TEXT,
  outcome TEXT NOT NULL DEFAULT ''
);
CREATE TABLE run_records (
  run INTEGER NOT NULL REFERENCES runs (id),
  seq INTEGER NOT NULL,
  kind TEXT NOT NULL,
  body TEXT NOT NULL,
  PRIMARY KEY (run, seq)
) WITHOUT ROWID;
CREATE TRIGGER run_records_are_kept BEFORE DELETE ON run_records
BEGIN SELECT RAISE(ABORT, 'a run record is never deleted'); END;
CREATE TRIGGER run_records_stay BEFORE UPDATE ON run_records
BEGIN SELECT RAISE(ABORT, 'a run record is never rewritten'); END;
CREATE TRIGGER runs_are_kept BEFORE DELETE ON runs
BEGIN SELECT RAISE(ABORT, 'a run is never deleted'); END;
)sql";

// Version 4 marks the reviews of simulated reviewers (a delay model, an auto-approve policy): such an approval
// serves simulations only (docs/repository.md, "Simulated approvals"). The reviews older versions stored by
// mend's own simulated reviewer and auto-approve policy are recognised by the reviewer and reason those wrote;
// every other review, a person's, stays as it was. The column joins those a reviewed row never changes.
constexpr std::string_view version_4 = R"sql(
ALTER TABLE procedures ADD COLUMN simulated INTEGER NOT NULL DEFAULT 0 CHECK (simulated IN (0, 1));
UPDATE procedures SET simulated = 1
WHERE status <> 'proposed'
  AND ((reviewer = 'simulated reviewer' AND reason GLOB 'simulated review: *')
       OR reason GLOB 'auto-approve policy (simulation): *');
DROP TRIGGER reviewed_procedures_stay;
)sql";
// Since version 4: the columns a reviewed row never changes.
constexpr std::string_view reviewed_procedures_stay = R"sql(
CREATE TRIGGER reviewed_procedures_stay BEFORE UPDATE OF
  cell, name, code, contingency_name, category, failed, agent, part, description, source, reviewer, reason,
  reviewed_at, edits, created_at, simulated ON procedures
WHEN old.status <> 'proposed'
BEGIN SELECT RAISE(ABORT, 'a reviewed procedure is never rewritten: store an edit as a new proposal'); END;
)sql";

// Version 5 admits the source `instruction`, the instruction reader's procedures, which older versions stored
// as `human`. The CHECK on the source is widened in place (SQLite's way of loosening a constraint without
// copying the table: its text in the schema, and the schema's version moved on, so every connection reads it
// anew); the entries the instruction reader wrote, known by their generation attempt, are then marked as its.
// The triggers are lifted for that one correction of provenance; code, contingency and reviews stay as they were.
constexpr std::string_view widen_source_check = R"sql(
PRAGMA writable_schema = ON;
UPDATE sqlite_schema SET sql = replace(sql, '''llm-language'', ''human'')', '''llm-language'', ''human'', ''instruction'')')
WHERE type = 'table' AND name = 'procedures';
)sql";
constexpr std::string_view version_5 = R"sql(
DROP TRIGGER reviewed_procedures_stay;
UPDATE procedures SET source = 'instruction'
WHERE source = 'human' AND edits IS NULL
  AND id IN (SELECT procedure FROM attempts WHERE generator = 'instruction');
)sql";

std::expected<long long, model::Error> pragma_value(const Connection& db, std::string_view pragma) {
  auto s = db.prepare("PRAGMA " + std::string(pragma), ErrorKind::unreadable);
  if (!s) return std::unexpected(s.error());
  auto row = s->step();
  if (!row) return std::unexpected(row.error());
  return *row ? s->integer(0) : 0;
}

std::expected<bool, model::Error> has_tables(const Connection& db) {
  auto s = db.prepare("SELECT count(*) FROM sqlite_schema", ErrorKind::unreadable);
  if (!s) return std::unexpected(s.error());
  auto row = s->step();
  if (!row) return std::unexpected(row.error());
  return s->integer(0) > 0;
}

model::Error unreadable(const Connection& db, std::string message) {
  return file_error(db.file(), ErrorKind::unreadable, std::move(message));
}

// Version 2 indexes the words of the procedures version 1 stored.
std::expected<void, model::Error> index_stored_procedures(const Connection& db) {
  auto s = db.prepare("SELECT id, code FROM procedures", ErrorKind::unreadable);
  if (!s) return std::unexpected(s.error());
  for (;;) {
    auto row = s->step();
    if (!row) return std::unexpected(row.error());
    if (!*row) return {};
    const long long id = s->integer(0);
    auto parsed = procedure::parse_code(s->text(1));
    if (!parsed || parsed->size() != 1)
      return std::unexpected(unreadable(db, "entry " + std::to_string(id) + " holds no readable procedure (" +
                                                (parsed ? "several functions" : parsed.error().message) + ")"));
    if (auto indexed = index_words(db, id, parsed->front()); !indexed) return indexed;
  }
}

// The CHECK of version 5 on the source, written over that of version 1; then the schema's version moves on.
std::expected<void, model::Error> widen_source(const Connection& db) {
  auto schema = pragma_value(db, "schema_version");
  if (!schema) return std::unexpected(schema.error());
  if (auto done = db.exec(widen_source_check, ErrorKind::unwritable); !done) return done;
  bool widened = false;
  {  // the statement ends before the schema's version moves
    auto s = db.prepare("SELECT instr(sql, '''human'', ''instruction'')') FROM sqlite_schema WHERE name = 'procedures'",
                        ErrorKind::unreadable);
    if (!s) return std::unexpected(s.error());
    auto row = s->step();
    if (!row) return std::unexpected(row.error());
    widened = *row && s->integer(0) > 0;
  }
  if (!widened)
    return std::unexpected(unreadable(db, "has a procedures table of an unknown form: its source check is not version 1's"));
  return db.exec("PRAGMA schema_version = " + std::to_string(*schema + 1) + "; PRAGMA writable_schema = OFF",
                 ErrorKind::unwritable);
}

}  // namespace

std::expected<bool, model::Error> up_to_date(const Connection& db) {
  auto app = pragma_value(db, "application_id");
  if (!app) return std::unexpected(app.error());
  auto version = pragma_value(db, "user_version");
  if (!version) return std::unexpected(version.error());
  auto tables = has_tables(db);
  if (!tables) return std::unexpected(tables.error());
  if (*app != application_id && (*app != 0 || *tables))
    return std::unexpected(unreadable(db, "is an SQLite file of another program, not a mend repository"));
  if (*version > Repository::schema_version)
    return std::unexpected(unreadable(db, "has schema version " + std::to_string(*version) + "; this mend reads up to " +
                                              std::to_string(Repository::schema_version) + ": use a newer mend"));
  return *version == Repository::schema_version && *app == application_id;
}

std::expected<void, model::Error> migrate(const Connection& db) {
  auto current = up_to_date(db);
  if (!current) return std::unexpected(current.error());
  if (*current) return {};  // another process migrated it first
  auto version = pragma_value(db, "user_version");
  if (!version) return std::unexpected(version.error());
  const std::array<std::string, 5> steps{std::string(version_1), std::string(version_2), std::string(version_3),
                                         std::string(version_4) + std::string(reviewed_procedures_stay),
                                         std::string(version_5) + std::string(reviewed_procedures_stay)};
  for (long long v = *version; v < Repository::schema_version; ++v) {
    if (v + 1 == 5)
      if (auto widened = widen_source(db); !widened) return widened;
    if (auto done = db.exec(steps.at(static_cast<std::size_t>(v)), ErrorKind::unwritable); !done) return done;
    if (v + 1 == 2)
      if (auto indexed = index_stored_procedures(db); !indexed) return indexed;
  }
  return db.exec("PRAGMA application_id = " + std::to_string(application_id) + "; PRAGMA user_version = " +
                     std::to_string(Repository::schema_version),
                 ErrorKind::unwritable);
}

}  // namespace mend::repository::detail
