// One live process per run (docs/run.md): an open-file-description lock on a byte range of the repository
// file. No extra file, released by the kernel when the holder ends however it ends (kill -9 included), and,
// unlike a POSIX lock, not dropped when SQLite closes a descriptor of its own on the same file.
#include "database.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <limits>
#include <map>
#include <mutex>
#include <set>
#include <system_error>
#include <utility>

namespace mend::repository {

// The descriptor a process locks a repository file's runs through, and the runs it holds. It stays open for
// the process's life: closing any descriptor of a file drops every POSIX lock the process holds on it, and
// SQLite's are POSIX locks. Runs are unlocked instead.
struct RunLock::File {
  int fd = -1;
  std::set<RunId> held;
};

namespace {

// Far above SQLite's lock bytes (1 GiB and the 510 after it); the file never grows there, nor need it.
constexpr off_t first_byte = off_t{1} << 40;
// One range per run, as wide as any pid (pid_max is at most 2^22): the holder keeps only the byte at its
// own pid, so a process that is refused can tell whose lock it met.
constexpr off_t per_run = off_t{1} << 22;
constexpr RunId last_lockable = (std::numeric_limits<off_t>::max() - first_byte) / per_run - 1;

std::mutex files_mutex;
std::map<std::pair<dev_t, ino_t>, RunLock::File>& files() {
  static std::map<std::pair<dev_t, ino_t>, RunLock::File> open;
  return open;
}

off_t start_of(RunId run) { return first_byte + static_cast<off_t>(run) * per_run; }

bool set(int fd, short type, off_t start, off_t length) {
  struct flock f {};
  f.l_type = type;
  f.l_whence = SEEK_SET;
  f.l_start = start;
  f.l_len = length;
  return ::fcntl(fd, F_OFD_SETLK, &f) == 0;
}

// The pid of the process that holds the run, 0 when it cannot be told (it is still narrowing its lock).
long holder(int fd, off_t start) {
  struct flock f {};
  f.l_type = F_WRLCK;
  f.l_whence = SEEK_SET;
  f.l_start = start;
  f.l_len = per_run;
  if (::fcntl(fd, F_OFD_GETLK, &f) != 0 || f.l_type == F_UNLCK) return 0;
  return static_cast<long>(f.l_start - start);
}

std::string cause(int error) { return std::generic_category().message(error); }

}  // namespace

RunLock::RunLock(RunLock&& other) noexcept
    : file_(std::exchange(other.file_, nullptr)), run_(std::exchange(other.run_, 0)) {}

RunLock& RunLock::operator=(RunLock&& other) noexcept {
  if (this != &other) {
    release();
    file_ = std::exchange(other.file_, nullptr);
    run_ = std::exchange(other.run_, 0);
  }
  return *this;
}

RunLock::~RunLock() { release(); }

void RunLock::release() {
  if (!file_) return;
  const std::lock_guard guard(files_mutex);
  set(file_->fd, F_UNLCK, start_of(run_), per_run);
  file_->held.erase(run_);
  file_ = nullptr;
}

std::expected<RunLock, model::Error> Repository::lock_run(RunId run) const {
  const auto& path = file();
  auto failed = [&](const std::string& why) {
    return std::unexpected(detail::file_error(path, model::ErrorKind::unwritable, why));
  };
  const std::string name = "run " + std::to_string(run);
  if (run < 1 || run > last_lockable) return failed("has no " + name);
  auto busy = [&](long pid) {
    const std::string who = pid > 0 ? "process " + std::to_string(pid) : "another process";
    return failed(name + " is being run by " + who +
                  " at this moment, so it was left as it is: wait for that process to end, or stop it (Ctrl-C" +
                  (pid > 0 ? ", or kill " + std::to_string(pid) : std::string()) + "), then resume the run again");
  };

  const std::lock_guard guard(files_mutex);
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return failed("cannot be opened to lock " + name + " (" + cause(errno) + ")");
  RunLock::File& locked = files()[{st.st_dev, st.st_ino}];
  if (locked.fd < 0) {
    locked.fd = ::open(path.c_str(), O_RDWR | O_CLOEXEC);
    if (locked.fd < 0) return failed("cannot be opened to lock " + name + " (" + cause(errno) + ")");
  }
  // Locks of one open file description never conflict with each other: this process's own runs are counted.
  if (locked.held.contains(run)) return busy(::getpid());
  const off_t start = start_of(run);
  if (!set(locked.fd, F_WRLCK, start, per_run)) {
    const int error = errno;
    if (error == EAGAIN || error == EACCES) return busy(holder(locked.fd, start));
    return failed("cannot lock " + name + " (" + cause(error) +
                  "): on a file system without locks it cannot be told whether another process runs it");
  }
  // Narrowed to the byte at our pid (Linux pids are below 2^22); the range is never free meanwhile.
  const pid_t pid = ::getpid();
  if (pid > 0 && pid < per_run) {
    const off_t mine = start + pid;
    if (!set(locked.fd, F_UNLCK, start, pid) || !set(locked.fd, F_UNLCK, mine + 1, per_run - pid - 1)) {
      const int error = errno;
      set(locked.fd, F_UNLCK, start, per_run);
      return failed("cannot lock " + name + " (" + cause(error) + ")");
    }
  }
  locked.held.insert(run);
  return RunLock(&locked, run);
}

}  // namespace mend::repository
