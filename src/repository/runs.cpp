// The run log: `mend run` appends a run's events, plans and approvals here as they happen (docs/run.md).
#include "database.hpp"

namespace mend::repository {

using model::ErrorKind;

std::expected<RunId, model::Error> Repository::start_run(std::string_view header) {
  const auto& db = db_->db;
  auto s = db.prepare("INSERT INTO runs (header, started_at) VALUES (?1, " + std::string(now_sql) + ")",
                      ErrorKind::unwritable);
  if (!s) return std::unexpected(s.error());
  s->bind(1, header);
  if (auto done = s->run(); !done) return std::unexpected(done.error());
  return db.last_insert_id();
}

std::expected<void, model::Error> Repository::append_run_record(RunId run, std::string_view kind,
                                                                std::string_view body) {
  auto s = db_->db.prepare(
      "INSERT INTO run_records (run, seq, kind, body) "
      "SELECT ?1, coalesce(max(seq), 0) + 1, ?2, ?3 FROM run_records WHERE run = ?1",
      ErrorKind::unwritable);
  if (!s) return std::unexpected(s.error());
  s->bind(1, run).bind(2, kind).bind(3, body);
  return s->run();
}

std::expected<void, model::Error> Repository::finish_run(RunId run, std::string_view outcome) {
  auto s = db_->db.prepare("UPDATE runs SET finished_at = " + std::string(now_sql) +
                               ", outcome = ?2 WHERE id = ?1 AND finished_at IS NULL",
                           ErrorKind::unwritable);
  if (!s) return std::unexpected(s.error());
  s->bind(1, run).bind(2, outcome);
  return s->run();
}

std::expected<StoredRun, model::Error> Repository::run(RunId id) const {
  const auto& db = db_->db;
  auto s = db.prepare("SELECT header, started_at, finished_at, outcome FROM runs WHERE id = ?1", ErrorKind::unreadable);
  if (!s) return std::unexpected(s.error());
  s->bind(1, id);
  auto row = s->step();
  if (!row) return std::unexpected(row.error());
  if (!*row) {
    auto last = db.prepare("SELECT coalesce(max(id), 0) FROM runs", ErrorKind::unreadable);
    if (!last) return std::unexpected(last.error());
    auto counted = last->step();
    if (!counted) return std::unexpected(counted.error());
    const long long n = last->integer(0);
    return std::unexpected(detail::file_error(
        db.file(), ErrorKind::unreadable,
        "has no run " + std::to_string(id) +
            (n == 0 ? " (no run was logged in it)" : " (its runs are 1 to " + std::to_string(n) + ")")));
  }
  StoredRun r{.id = id, .header = s->text(0), .started_at = s->text(1), .outcome = s->text(3)};
  if (!s->is_null(2)) r.finished_at = s->text(2);
  auto records = db.prepare("SELECT seq, kind, body FROM run_records WHERE run = ?1 ORDER BY seq", ErrorKind::unreadable);
  if (!records) return std::unexpected(records.error());
  records->bind(1, id);
  for (;;) {
    auto next = records->step();
    if (!next) return std::unexpected(next.error());
    if (!*next) return r;
    r.records.push_back({records->integer(0), records->text(1), records->text(2)});
  }
}

}  // namespace mend::repository
