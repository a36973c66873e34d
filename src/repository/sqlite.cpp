#include "sqlite.hpp"

#include <sqlite3.h>

#include <cctype>

namespace mend::repository::detail {
namespace {

model::Error failure(const std::string& file, std::string_view what, const char* message, model::ErrorKind kind) {
  return file_error(file, kind, std::string(what) + ": " + (message ? message : "unknown SQLite error"));
}

// SQLite's "database is locked", said so that the operator knows who holds the lock and what to do.
model::Error failure(const std::string& file, int rc, std::string_view what, const char* message,
                     model::ErrorKind kind) {
  if ((rc & 0xff) != SQLITE_BUSY) return failure(file, what, message, kind);
  return file_error(file, model::ErrorKind::unwritable,
                    "another process is writing to the repository and kept its write lock for more than " +
                        std::to_string(busy_timeout_ms / 1000) +
                        " s (a `mend run --review terminal` holds it while its reviewer decides, an import while it "
                        "stores): nothing was written; run this again when that process has finished, or end it");
}

// The file as an SQLite URI (every byte that could be read as URI syntax percent-encoded).
std::string file_uri(const std::filesystem::path& file, std::string_view query) {
  static constexpr char hex[] = "0123456789ABCDEF";
  std::string out = "file:";
  for (unsigned char c : std::filesystem::absolute(file).string()) {
    if (std::isalnum(c) || c == '/' || c == '.' || c == '-' || c == '_' || c == '~') {
      out += static_cast<char>(c);
    } else {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out + "?" + std::string(query);
}

}  // namespace

model::Error file_error(const std::filesystem::path& file, model::ErrorKind kind, std::string message,
                        model::Diagnostics details) {
  model::Diagnostics all;
  all.error("repository", message, {file.string(), 0, 0});
  all.append(details);
  return model::Error{file.string() + ": " + message, std::move(all), kind};
}

Statement::~Statement() { sqlite3_finalize(s_); }

Statement& Statement::bind(int index, std::string_view text) {
  sqlite3_bind_text(s_, index, text.data(), static_cast<int>(text.size()), SQLITE_TRANSIENT);
  return *this;
}
Statement& Statement::bind(int index, long long value) {
  sqlite3_bind_int64(s_, index, value);
  return *this;
}
Statement& Statement::bind(int index, double value) {
  sqlite3_bind_double(s_, index, value);
  return *this;
}
Statement& Statement::bind(int index, std::nullopt_t) {
  sqlite3_bind_null(s_, index);
  return *this;
}

std::expected<bool, model::Error> Statement::step() {
  const int rc = sqlite3_step(s_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  const auto kind = sqlite3_stmt_readonly(s_) ? model::ErrorKind::unreadable : model::ErrorKind::unwritable;
  return std::unexpected(failure(file_, rc, sqlite3_stmt_readonly(s_) ? "cannot read" : "cannot write",
                                 sqlite3_errmsg(sqlite3_db_handle(s_)), kind));
}

std::expected<void, model::Error> Statement::run() {
  for (;;) {
    auto more = step();
    if (!more) return std::unexpected(more.error());
    if (!*more) return {};
  }
}

std::string Statement::text(int column) const {
  const auto* bytes = sqlite3_column_text(s_, column);
  return bytes ? std::string(reinterpret_cast<const char*>(bytes), static_cast<std::size_t>(sqlite3_column_bytes(s_, column)))
               : std::string();
}
long long Statement::integer(int column) const { return sqlite3_column_int64(s_, column); }
double Statement::real(int column) const { return sqlite3_column_double(s_, column); }
bool Statement::is_null(int column) const { return sqlite3_column_type(s_, column) == SQLITE_NULL; }
std::optional<long long> Statement::optional_integer(int column) const {
  return is_null(column) ? std::nullopt : std::optional(integer(column));
}
std::optional<double> Statement::optional_real(int column) const {
  return is_null(column) ? std::nullopt : std::optional(real(column));
}

std::expected<Connection, model::Error> Connection::open(const std::filesystem::path& file, Access access) {
  sqlite3* db = nullptr;
  int flags = SQLITE_OPEN_NOMUTEX;
  std::string name = file.string();
  switch (access) {
    case Access::read: flags |= SQLITE_OPEN_READONLY; break;
    case Access::immutable:
      flags |= SQLITE_OPEN_READONLY | SQLITE_OPEN_URI;
      name = file_uri(file, "mode=ro&immutable=1");
      break;
    case Access::write: flags |= SQLITE_OPEN_READWRITE; break;
    case Access::create: flags |= SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE; break;
  }
  const int rc = sqlite3_open_v2(name.c_str(), &db, flags, nullptr);
  if (rc != SQLITE_OK) {
    const std::string message = db ? sqlite3_errmsg(db) : sqlite3_errstr(rc);
    sqlite3_close(db);
    return std::unexpected(failure(file.string(), "cannot open the repository", message.c_str(),
                                   model::ErrorKind::unreadable));
  }
  sqlite3_extended_result_codes(db, 1);
  sqlite3_busy_timeout(db, busy_timeout_ms);  // another mend writing: wait for it rather than fail at once
  return Connection(db, file);
}

Connection::~Connection() { sqlite3_close(db_); }

std::expected<Statement, model::Error> Connection::prepare(std::string_view sql, model::ErrorKind kind) const {
  sqlite3_stmt* s = nullptr;
  if (sqlite3_prepare_v2(db_, sql.data(), static_cast<int>(sql.size()), &s, nullptr) != SQLITE_OK) {
    sqlite3_finalize(s);
    return std::unexpected(error("cannot prepare a query", kind));
  }
  return Statement(s, file_.string());
}

std::expected<void, model::Error> Connection::exec(std::string_view sql, model::ErrorKind kind) const {
  char* message = nullptr;
  if (const int rc = sqlite3_exec(db_, std::string(sql).c_str(), nullptr, nullptr, &message); rc != SQLITE_OK) {
    auto e = failure(file_.string(), rc, kind == model::ErrorKind::unwritable ? "cannot write" : "cannot read", message,
                     kind);
    sqlite3_free(message);
    return std::unexpected(e);
  }
  return {};
}

long long Connection::last_insert_id() const { return sqlite3_last_insert_rowid(db_); }
long long Connection::changes() const { return sqlite3_changes64(db_); }

model::Error Connection::error(std::string_view what, model::ErrorKind kind) const {
  return failure(file_.string(), what, sqlite3_errmsg(db_), kind);
}

}  // namespace mend::repository::detail
