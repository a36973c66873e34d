#pragma once
// The repository (docs/repository.md): mend's memory of contingency handling procedures, one embedded SQLite
// file. It keeps each procedure in canonical code form with the contingency and the cell it was written for,
// where it came from, its review, and every generation attempt; it finds the approved procedures most like a
// new contingency. Nothing approved is ever lost: approved rows are never deleted or rewritten, an edit is a
// new proposed row, and approving it supersedes the old one. Every write is one transaction.
#include <mend/generate/generator.hpp>
#include <mend/model/attempt.hpp>
#include <mend/model/cell.hpp>
#include <mend/model/contingency.hpp>
#include <mend/model/diagnostic.hpp>
#include <mend/procedure/procedure.hpp>
#include <mend/procedure/validate.hpp>

#include <cstddef>
#include <expected>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mend::repository {

// Where a procedure came from.
// Where an entry came from: a seed file, a generator (generate::Source; `instruction` = the instruction
// reader's reading of an expert's instruction) or a person (`human`: imported, or an expert's edit).
enum class Source { seed, case_based, llm_code, llm_tree, llm_language, human, instruction };
// proposed -> approved | rejected | superseded (an edit of it was approved); approved -> superseded.
enum class Status { proposed, approved, rejected, superseded };
[[nodiscard]] std::string_view to_string(Source);  // "seed", "case-based", "llm-code", ...
[[nodiscard]] std::string_view to_string(Status);
[[nodiscard]] std::optional<Source> parse_source(std::string_view);
[[nodiscard]] Source source_of(generate::Source generator);  // the entry source of what a generator made
[[nodiscard]] std::optional<Status> parse_status(std::string_view);
[[nodiscard]] std::string source_names();  // "seed, case-based, ..." for messages and --help

using EntryId = long long;

// What retrieval compares beside the words, read off the cell the contingency happened in.
struct Signals {
  std::string agent_kind;  // human | robot | mobile: the kind of the contingency's agent; empty when none
  std::string station;     // the agent's station, else that of an agent able to do the failed node's first task
  bool operator==(const Signals&) const = default;
};
[[nodiscard]] Signals signals(const model::Contingency& contingency, const model::Cell& cell);

struct Review {
  std::string reviewer;
  std::string reason;
  std::string time;  // ISO 8601 UTC, set by the repository
  // Made by a simulated reviewer (a delay model, an auto-approve policy), not a person: such an approval
  // serves simulations only (Use).
  bool simulated = false;
};

// The free texts an entry keeps beside its code, which `repo export` writes into procedure files: a name (the
// reviewer, the cell) is one line of at most 256 bytes, a reason may break lines and holds at most 2000 bytes
// (so that its exported line stays under the 4096 characters a procedure file's line may have). Both are UTF-8
// without control characters other than a tab (and, in a reason, a line break).
enum class FreeText { name, reason };
inline constexpr std::size_t max_name_bytes = 256;
inline constexpr std::size_t max_reason_bytes = 2000;
// What the repository refuses in such a text ("is not UTF-8 (byte 0xff at byte offset 3)", "holds the control
// character U+001B at byte offset 5", "is 300 bytes long, more than the limit of 256"), or nullopt.
[[nodiscard]] std::optional<std::string> stored_text_problem(std::string_view text, FreeText kind);
// Who asks for approved procedures. Approvals of simulated reviewers are served to simulations only; real
// use (a run a person reviews, mend recover --from-repo, a proposal for review) never sees them.
enum class Use { real, simulation };

// One stored procedure.
struct Entry {
  EntryId id = 0;
  std::string cell;  // the name of the cell it was written for
  procedure::Procedure procedure;
  std::string code;  // the canonical code form, as stored (procedure::print_code)
  Source source = Source::human;
  Status status = Status::proposed;
  Signals signals;
  std::string created;                // ISO 8601 UTC
  std::optional<Review> review;       // the approval or rejection
  std::optional<EntryId> edits;       // the entry this one is an edit of
  std::optional<EntryId> superseded_by;
};

// A procedure to store as proposed.
struct Proposal {
  procedure::Procedure procedure;
  std::string cell;
  Source source = Source::human;
  Signals signals;
  std::optional<EntryId> edits;  // set for an edit: approving the new entry supersedes this one
};

struct StoredAttempt {
  EntryId id = 0;
  std::optional<EntryId> entry;  // the proposal it produced, if any
  std::string cell;
  model::Contingency contingency;
  model::Attempt attempt;
  std::string time;  // ISO 8601 UTC
};

struct Filter {
  std::optional<Status> status;
  std::string cell;  // empty = every cell
};

// A new contingency to find stored procedures for.
struct Query {
  model::Contingency contingency;
  std::string cell;  // the cell it happened in (same-cell entries rank higher)
  Signals signals;
  std::size_t k = 3;
  Use use = Use::real;
};

// One approved entry found, with how its score came about (docs/repository.md, "Retrieval").
struct Match {
  Entry entry;
  double score = 0;
  double text = 0;  // BM25 relevance of the words, scaled so the best match of the query has 1
  std::vector<std::string> shared_words;  // the query's words the entry has too (before stemming)
  bool same_category = false;
  bool same_agent_kind = false;
  bool same_station = false;
  bool same_cell = false;
};

using RunId = long long;
struct RunRecord {
  long long seq = 0;  // 1, 2, ... in the order appended
  std::string kind;
  std::string body;
};
struct StoredRun {
  RunId id = 0;
  std::string header;
  std::string started_at;
  std::optional<std::string> finished_at;  // unset: the run was stopped before its end (resume it)
  std::string outcome;
  std::vector<RunRecord> records;
};

// A run held by this process (lock_run): while it lives, no other process can hold the same run. The kernel
// releases it when the process ends, however it ends.
class RunLock {
 public:
  RunLock(RunLock&& other) noexcept;
  RunLock& operator=(RunLock&& other) noexcept;
  ~RunLock();
  struct File;  // the repository file as this process locks it (run_lock.cpp)

 private:
  friend class Repository;
  RunLock(File* file, RunId run) : file_(file), run_(run) {}
  void release();
  File* file_ = nullptr;
  RunId run_ = 0;
};

// What approval checks the procedure against: the cell it was written for.
struct Approval {
  Review review;
  const model::Cell* cell = nullptr;
  procedure::ValidateOptions validate;
};

class Repository {
 public:
  // The schema version this build writes; older files are migrated when opened.
  static constexpr int schema_version = 5;

  // `create` makes a new repository when the file is absent; `existing` refuses to (for commands that review or
  // run, so a mistyped name is an error, not a new empty file); `read` refuses to as well, and opens the file
  // read-only: it writes nothing, never takes the write lock, so it never waits for a writer, and reads a file
  // in a read-only folder too. Its write methods fail.
  enum class Open { create, existing, read };
  // Opens the file and migrates an older schema (in one transaction); opening a file of the current schema writes
  // nothing and takes no lock, also with `create` and `existing` (a write method takes the write lock). Nothing
  // is written to a file that is not a repository. Errors (unreadable) name the file: absent or an SQLite
  // database without tables (unless `create`), not a regular file, an empty file (also with `create`: it may be
  // a repository lost in a failed copy), not an SQLite file, a file of another program, a newer schema.
  [[nodiscard]] static std::expected<Repository, model::Error> open(const std::filesystem::path& file,
                                                                   Open mode = Open::create);
  Repository(Repository&&) noexcept;
  Repository& operator=(Repository&&) noexcept;
  ~Repository();

  [[nodiscard]] const std::filesystem::path& file() const;

  // Runs `work` as one transaction: everything it stores is kept, or nothing (an error from `work`, or a
  // failed commit). The write methods below are each one transaction of their own, or part of this one.
  std::expected<void, model::Error> transaction(const std::function<std::expected<void, model::Error>()>& work);

  // Stores a proposal with the attempts that led to it.
  std::expected<EntryId, model::Error> propose(const Proposal& proposal,
                                               const std::vector<model::Attempt>& attempts = {});
  // Stores attempts that produced no proposal (every try is kept).
  std::expected<void, model::Error> record_attempts(const std::string& cell, const model::Contingency& contingency,
                                                    const std::vector<model::Attempt>& attempts);

  // Approves a proposed entry after validating it against its cell (errors: `invalid`, with every finding);
  // returns the validation's warnings. An edit's approval supersedes the entry it edits. The review's reviewer
  // and reason, the proposal's cell name: what stored_text_problem refuses is `invalid`, and nothing is stored.
  std::expected<model::Diagnostics, model::Error> approve(EntryId id, const Approval& approval);
  std::expected<void, model::Error> reject(EntryId id, Review review);

  [[nodiscard]] std::expected<Entry, model::Error> get(EntryId id) const;
  [[nodiscard]] std::expected<std::vector<Entry>, model::Error> list(const Filter& filter = {}) const;
  // The stored entry with exactly this cell and code, if any (import stores a procedure once).
  [[nodiscard]] std::expected<std::optional<EntryId>, model::Error> find(const std::string& cell,
                                                                       const std::string& code) const;
  [[nodiscard]] std::expected<std::vector<StoredAttempt>, model::Error> attempts(EntryId id) const;
  // The k approved entries most like the query, best first; only entries that share a word or a signal, and
  // approvals of simulated reviewers only for a simulation (Query::use).
  [[nodiscard]] std::expected<std::vector<Match>, model::Error> search(const Query& query) const;

  // The run log (docs/run.md). The header holds what the run was started with; records follow in the order
  // appended, each committed before the call returns (or with the caller's transaction).
  std::expected<RunId, model::Error> start_run(std::string_view header);
  std::expected<void, model::Error> append_run_record(RunId run, std::string_view kind, std::string_view body);
  std::expected<void, model::Error> finish_run(RunId run, std::string_view outcome);
  // The run with its records; an unknown id is `unreadable` and names the runs there are.
  [[nodiscard]] std::expected<StoredRun, model::Error> run(RunId run) const;
  // Holds the run for this process, at once or not at all: when another process holds it, the error
  // (`unwritable`) names the run, that process's pid and what to do. Nothing is written to the file.
  [[nodiscard]] std::expected<RunLock, model::Error> lock_run(RunId run) const;

 private:
  struct Database;
  explicit Repository(std::unique_ptr<Database> db);
  std::unique_ptr<Database> db_;
};

// The words retrieval indexes for an id or a text: the id's words (model::id_words), further split at
// letter case changes and other punctuation, lower case, trailing digits dropped ("cover1" -> "cover"),
// single letters and English function words ("the", "from", "not") left out.
[[nodiscard]] std::vector<std::string> search_words(std::string_view text);

}  // namespace mend::repository
