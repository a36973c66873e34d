#pragma once
// The repository's connection, shared by the files of the module that implement Repository.
#include "sqlite.hpp"

#include <mend/repository/repository.hpp>

namespace mend::repository {

struct Repository::Database {
  detail::Connection db;
  int depth = 0;  // nested transactions are savepoints
};

}  // namespace mend::repository
