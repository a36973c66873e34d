#include "inspect.hpp"

#include "sqlite.hpp"

#include <array>
#include <fstream>
#include <string_view>

#include <unistd.h>

namespace mend::repository::detail {
namespace {

using model::ErrorKind;

// The first 100 bytes of every SQLite database file (https://www.sqlite.org/fileformat.html).
constexpr std::size_t header_size = 100;
constexpr std::string_view magic{"SQLite format 3\0", 16};
constexpr std::size_t application_id_offset = 68;

model::Error refused(const std::filesystem::path& file, std::string message) {
  return file_error(file, ErrorKind::unreadable, std::move(message));
}

model::Error foreign(const std::filesystem::path& file) {
  return refused(file, "is an SQLite file of another program, not a mend repository; it was left as it was: name "
                       "the repository with --repo FILE");
}

std::string kind_of(std::filesystem::file_type type) {
  switch (type) {
    case std::filesystem::file_type::directory: return "a directory";
    case std::filesystem::file_type::character: return "a character device";
    case std::filesystem::file_type::block: return "a block device";
    case std::filesystem::file_type::fifo: return "a FIFO (named pipe)";
    case std::filesystem::file_type::socket: return "a socket";
    default: return "not a regular file";
  }
}

// Whether an SQLite database the header does not tell apart (application id 0) holds tables, or is mend's
// after all (a repository created by a process killed before its first checkpoint has its id in the -wal).
std::expected<Found, model::Error> look_inside(const std::filesystem::path& file) {
  // Without a -wal file the database file is the whole database: read it without locks or -shm/-wal files,
  // so that nothing is created beside another program's file.
  auto db = Connection::open(file, has_wal_file(file) ? Access::read : Access::immutable);
  if (!db) return std::unexpected(db.error());
  auto s = db->prepare("SELECT (SELECT count(*) FROM sqlite_schema), (SELECT application_id FROM pragma_application_id)",
                       ErrorKind::unreadable);
  if (!s) return std::unexpected(s.error());
  auto row = s->step();
  if (!row) return std::unexpected(row.error());
  if (s->integer(1) == application_id) return Found::repository;
  if (s->integer(0) > 0 || s->integer(1) != 0) return std::unexpected(foreign(file));
  return Found::empty_database;
}

}  // namespace

std::expected<Found, model::Error> inspect(const std::filesystem::path& file) {
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (status.type() == std::filesystem::file_type::not_found) return Found::absent;
  if (ec) return std::unexpected(refused(file, "cannot read it: " + ec.message()));
  if (status.type() != std::filesystem::file_type::regular)
    return std::unexpected(refused(file, "is " + kind_of(status.type()) +
                                             ", not a repository file: name an SQLite file (or a new path) with "
                                             "--repo FILE"));
  const auto size = std::filesystem::file_size(file, ec);
  if (ec) return std::unexpected(refused(file, "cannot read it: " + ec.message()));
  if (size == 0)
    return std::unexpected(refused(file, "is not a mend repository (an empty file, perhaps a repository lost in a "
                                         "failed copy): delete it to start a new repository there, or name a new "
                                         "path with --repo FILE"));
  std::array<char, header_size> header{};
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::unexpected(refused(file, "cannot read it (permission denied?)"));
  in.read(header.data(), header.size());
  if (in.gcount() != static_cast<std::streamsize>(header.size()) ||
      std::string_view(header.data(), magic.size()) != magic)
    return std::unexpected(refused(file, "is not an SQLite file, so not a mend repository: name the repository with "
                                         "--repo FILE"));
  long long id = 0;
  for (std::size_t i = 0; i < 4; ++i) id = id << 8 | static_cast<unsigned char>(header[application_id_offset + i]);
  if (id == application_id) return Found::repository;
  if (id != 0) return std::unexpected(foreign(file));
  return look_inside(file);
}

bool writable(const std::filesystem::path& file) {
  return ::access(file.c_str(), W_OK) == 0 && !folder_is_read_only(file);
}

bool has_wal_file(const std::filesystem::path& file) {
  std::error_code ec;
  return std::filesystem::exists(file.string() + "-wal", ec);
}

bool folder_is_read_only(const std::filesystem::path& file) {
  const auto folder = std::filesystem::absolute(file).parent_path();
  return ::access(folder.c_str(), W_OK) != 0;
}

}  // namespace mend::repository::detail
