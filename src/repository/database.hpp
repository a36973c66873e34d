#pragma once
// The repository's connection, shared by the files of the module that implement Repository.
#include "sqlite.hpp"

#include <mend/repository/repository.hpp>

namespace mend::repository {

// The moment a row is written, as SQL: UTC, ISO 8601 with milliseconds.
inline constexpr std::string_view now_sql = "strftime('%Y-%m-%dT%H:%M:%fZ', 'now')";

struct Repository::Database {
  detail::Connection db;
  int depth = 0;  // nested transactions are savepoints
  bool read_only = false;  // Repository::Open::read: transaction() refuses
};

}  // namespace mend::repository
