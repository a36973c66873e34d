#pragma once
// What is at the repository's path, found before SQLite opens it for real, so that a file that is not a mend
// repository (a device, an empty file, another program's SQLite file) is refused with nothing written to it or
// beside it. Private to the repository module.
#include <mend/model/diagnostic.hpp>

#include <expected>
#include <filesystem>

namespace mend::repository::detail {

// PRAGMA application_id of a mend repository ("mend" in ASCII): tells our files from other SQLite files.
inline constexpr long long application_id = 0x6d656e64;

enum class Found {
  absent,          // nothing there: a repository can be created
  empty_database,  // an SQLite database with no tables and no application id: as good as absent
  repository,      // a mend repository (its schema version is checked once it is open)
};

// Errors are `unreadable` and name the file: not a regular file, an empty file, not an SQLite file, an SQLite
// file of another program.
[[nodiscard]] std::expected<Found, model::Error> inspect(const std::filesystem::path& file);

// True when nobody can create files in the file's folder (so no process can be writing to the file in WAL
// mode, which needs its -wal file there).
[[nodiscard]] bool folder_is_read_only(const std::filesystem::path& file);

// True when this process may write the file and create its -wal and -shm files beside it.
[[nodiscard]] bool writable(const std::filesystem::path& file);

// True when the file's -wal file is there (a writer has it open, or left commits in it).
[[nodiscard]] bool has_wal_file(const std::filesystem::path& file);

}  // namespace mend::repository::detail
