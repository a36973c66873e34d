#pragma once
// A thin owner of an SQLite connection and its prepared statements, errors as model::Error naming the
// file. Private to the repository module.
#include <mend/model/diagnostic.hpp>

#include <expected>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

struct sqlite3;
struct sqlite3_stmt;

namespace mend::repository::detail {

// An error about the repository file: "<file>: <message>", its details the same as a diagnostic at the file
// followed by `details`, so every front end names the file once.
[[nodiscard]] model::Error file_error(const std::filesystem::path& file, model::ErrorKind kind, std::string message,
                                      model::Diagnostics details = {});

class Statement {
 public:
  Statement(sqlite3_stmt* statement, std::string file) : s_(statement), file_(std::move(file)) {}
  Statement(Statement&& other) noexcept : s_(other.s_), file_(std::move(other.file_)) { other.s_ = nullptr; }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  Statement& operator=(Statement&&) = delete;
  ~Statement();

  // Parameters are 1-based, as in SQL.
  Statement& bind(int index, std::string_view text);
  Statement& bind(int index, long long value);
  Statement& bind(int index, double value);
  Statement& bind(int index, std::nullopt_t);
  template <class T>
  Statement& bind(int index, const std::optional<T>& value) {
    return value ? bind(index, *value) : bind(index, std::nullopt);
  }

  // True when a row is ready, false when done. A failed write is `unwritable`, a failed read `unreadable`.
  [[nodiscard]] std::expected<bool, model::Error> step();
  // Steps to the end (statements that return no rows).
  [[nodiscard]] std::expected<void, model::Error> run();

  // Columns are 0-based, as in sqlite3_column_*.
  [[nodiscard]] std::string text(int column) const;
  [[nodiscard]] long long integer(int column) const;
  [[nodiscard]] double real(int column) const;
  [[nodiscard]] bool is_null(int column) const;
  [[nodiscard]] std::optional<long long> optional_integer(int column) const;
  [[nodiscard]] std::optional<double> optional_real(int column) const;

 private:
  sqlite3_stmt* s_;
  std::string file_;  // for messages
};

// How a connection opens its file. `read` never writes and never takes the write lock; `immutable` is a read
// that takes no lock at all and needs no -wal or -shm file: only right for a file nobody can be writing, such as
// one in a folder nobody can create files in.
enum class Access { read, immutable, write, create };

// How long a writer waits for another process's write lock before it gives up with a message that says so.
inline constexpr int busy_timeout_ms = 5000;

class Connection {
 public:
  // Opens (creating with `create`) the file; nothing is read yet, so a file that is not SQLite fails later.
  static std::expected<Connection, model::Error> open(const std::filesystem::path& file, Access access);
  Connection(Connection&& other) noexcept : db_(other.db_), file_(std::move(other.file_)) { other.db_ = nullptr; }
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;
  Connection& operator=(Connection&&) = delete;
  ~Connection();

  [[nodiscard]] std::expected<Statement, model::Error> prepare(std::string_view sql, model::ErrorKind kind) const;
  // Runs one or more statements without parameters.
  [[nodiscard]] std::expected<void, model::Error> exec(std::string_view sql, model::ErrorKind kind) const;
  [[nodiscard]] long long last_insert_id() const;
  [[nodiscard]] long long changes() const;  // rows the last statement changed
  [[nodiscard]] const std::filesystem::path& file() const { return file_; }
  // "<file>: <what>: <SQLite's message>", of the given kind.
  [[nodiscard]] model::Error error(std::string_view what, model::ErrorKind kind) const;

 private:
  Connection(sqlite3* db, std::filesystem::path file) : db_(db), file_(std::move(file)) {}
  sqlite3* db_;
  std::filesystem::path file_;
};

}  // namespace mend::repository::detail
