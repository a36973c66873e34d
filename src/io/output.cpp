#include <mend/io/output.hpp>

#include <mend/model/text_input.hpp>

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <iostream>
#include <random>
#include <string_view>
#include <system_error>
#include <utility>

namespace mend::io {
namespace {

namespace fs = std::filesystem;

// What went wrong with an output, as a diagnostic; `code` empty when nothing did.
struct Problem {
  std::string code;
  std::string message;
  std::string hint;
  [[nodiscard]] bool found() const { return !code.empty(); }
};

model::Error failure(const Problem& p) {
  model::Error e{p.message, {}, model::ErrorKind::unwritable};
  e.details.error(p.code, p.message, {}, {}, p.hint);
  return e;
}

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

std::string cause(int error) { return std::generic_category().message(error); }

bool names_a_file(const fs::path& p) { return !p.empty() && p != "-"; }

// One file: the same inode (hard and symbolic links included), or the same canonical path.
bool same_file(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  if (fs::equivalent(a, b, ec)) return true;
  const fs::path ca = fs::weakly_canonical(a, ec);
  if (ec) return false;
  const fs::path cb = fs::weakly_canonical(b, ec);
  return !ec && ca == cb;
}

// Writes all of text, resuming after short writes and signals; 0 or the errno of the failure.
int write_all(int fd, std::string_view text) {
  while (!text.empty()) {
    const ssize_t n = ::write(fd, text.data(), text.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    text.remove_prefix(static_cast<std::size_t>(n));
  }
  return 0;
}

// Closes fd and returns 0, or the first errno of fsync (when asked) and close.
int finish(int fd, bool sync) {
  int error = sync && ::fsync(fd) != 0 ? errno : 0;
  if (::close(fd) != 0 && error == 0) error = errno;
  return error;
}

// A target written through a temporary beside it: an unnamed file (O_TMPFILE), given a name only for the
// moment of the rename, so that a process killed while writing leaves nothing behind; or, on a file system
// without unnamed files, a hidden named one. Both stay empty for a target written in place.
struct Pending {
  fs::path target;
  fs::path temporary;
  int unnamed = -1;  // the written and synced unnamed file, still open
};

// The temporaries not renamed yet are removed however writing ends: an error, or an exception such as
// std::bad_alloc on the way.
struct PendingFiles {
  std::vector<Pending> files;
  explicit PendingFiles(std::size_t n) : files(n) {}
  PendingFiles(const PendingFiles&) = delete;
  PendingFiles& operator=(const PendingFiles&) = delete;
  ~PendingFiles() {
    for (const auto& p : files) {
      if (!p.temporary.empty()) ::unlink(p.temporary.c_str());
      if (p.unnamed >= 0) ::close(p.unnamed);
    }
  }
};

fs::path folder_of(const fs::path& target) { return target.has_parent_path() ? target.parent_path() : fs::path("."); }

// The hidden name of a temporary beside the target: .NAME.mend-N.tmp.
fs::path temporary_name(const fs::path& target, std::random_device& random) {
  return folder_of(target) / ("." + target.filename().string() + ".mend-" + std::to_string(random() % 1000000) + ".tmp");
}

// Gives the unnamed file a temporary name beside its target; 0 or the errno. Through /proc, else by the
// descriptor itself (AT_EMPTY_PATH, which needs a privilege).
int name_unnamed(Pending& p) {
  std::random_device random;
  const std::string by_proc = "/proc/self/fd/" + std::to_string(p.unnamed);
  int error = EEXIST;
  for (int attempt = 0; attempt < 100 && error == EEXIST; ++attempt) {
    p.temporary = temporary_name(p.target, random);
    error = ::linkat(AT_FDCWD, by_proc.c_str(), AT_FDCWD, p.temporary.c_str(), AT_SYMLINK_FOLLOW) == 0 ? 0 : errno;
    if (error == ENOENT) error = ::linkat(p.unnamed, "", AT_FDCWD, p.temporary.c_str(), AT_EMPTY_PATH) == 0 ? 0 : errno;
  }
  if (error != 0) p.temporary.clear();
  return error;
}

// What makes an output unacceptable before anything is written.
Problem refusal(const std::vector<fs::path>& outputs, std::size_t i, const std::vector<fs::path>& inputs) {
  const fs::path& out = outputs[i];
  if (!names_a_file(out)) return {"output-path-empty", "an output path is empty", "name a file"};
  std::error_code ec;
  const fs::file_status status = fs::status(out, ec);
  if (fs::is_directory(status))
    return {"output-is-directory", "cannot write " + quoted(out) + ": it is a directory", "name a file"};
  for (std::size_t j = 0; j < i; ++j)
    if (same_file(outputs[j], out))
      return {"outputs-collide",
              "refusing to write " + quoted(out) + ": " +
                  (outputs[j] == out ? "it is named as two outputs"
                                     : "it is the same file as the output " + quoted(outputs[j])),
              "give each output its own path"};
  // Devices and pipes (/dev/stdout, a terminal) may well be inputs too: only files can be replaced.
  if (fs::exists(status) && !fs::is_regular_file(status)) return {};
  for (const auto& in : inputs)
    if (names_a_file(in) && same_file(in, out))
      return {"output-is-input",
              "refusing to write " + quoted(out) + ": it is the input " + quoted(in) +
                  " of this command, which would be replaced",
              "choose another output path"};
  return {};
}

// Writes one file: in place for a device or pipe, else into a new temporary beside the (link-resolved)
// target, synced and carrying the target's permissions.
Problem write_one(const OutputFile& file, Pending& pending) {
  std::error_code ec;
  const fs::file_status status = fs::status(file.path, ec);
  if (fs::exists(status) && !fs::is_regular_file(status)) {
    pending.target = file.path;
    const int fd = ::open(file.path.c_str(), O_WRONLY | O_CLOEXEC);
    int error = fd < 0 ? errno : write_all(fd, file.text);
    if (fd >= 0)
      if (const int closed = finish(fd, false); error == 0) error = closed;
    if (error == 0) return {};
    return {"output-failed", "cannot write " + quoted(file.path) + " (" + cause(error) + ")",
            "check the device, or write to a file"};
  }
  // Through a symbolic link the file it points to is replaced, not the link.
  pending.target = fs::is_symlink(fs::symlink_status(file.path, ec)) ? fs::canonical(file.path, ec) : file.path;
  if (ec) pending.target = file.path;
  const fs::path folder = folder_of(pending.target);
  struct stat existing {};
  const bool replaces = ::stat(pending.target.c_str(), &existing) == 0;

  int fd = ::open(folder.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666);
  const bool unnamed = fd >= 0;
  std::random_device random;
  for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
    pending.temporary = temporary_name(pending.target, random);
    fd = ::open(pending.temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && errno != EEXIST) break;
  }
  if (fd < 0) {
    const int error = errno;
    pending.temporary.clear();
    return {"output-failed",
            "cannot write " + quoted(file.path) + ": cannot create a file in " + quoted(folder) + " (" + cause(error) +
                ")",
            "check that the folder exists and is writable"};
  }
  int error = replaces && ::fchmod(fd, existing.st_mode & 07777) != 0 ? errno : 0;
  if (error == 0) error = write_all(fd, file.text);
  if (unnamed && error == 0 && ::fsync(fd) != 0) error = errno;
  if (unnamed && error == 0) pending.unnamed = fd;  // named at the rename
  else if (const int closed = finish(fd, !unnamed); error == 0) error = closed;
  if (error == 0) return {};
  return {"output-failed", "cannot write " + quoted(file.path) + " (" + cause(error) + "); no output file was changed",
          "free space on the disk, or write elsewhere"};
}

// Makes the renames in a folder durable; a filesystem that cannot sync folders is not an error.
void sync_folder(const fs::path& target) {
  const int fd = ::open(folder_of(target).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

// The signals that end a command (Ctrl-C, kill, a closed terminal) wait, while they are held, until the
// outputs are whole: a command is never ended between the renames of its files.
class HoldEndingSignals {
 public:
  HoldEndingSignals() {
    sigset_t held;
    sigemptyset(&held);
    for (const int s : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) sigaddset(&held, s);
    pthread_sigmask(SIG_BLOCK, &held, &previous_);
  }
  ~HoldEndingSignals() { pthread_sigmask(SIG_SETMASK, &previous_, nullptr); }
  HoldEndingSignals(const HoldEndingSignals&) = delete;
  HoldEndingSignals& operator=(const HoldEndingSignals&) = delete;

 private:
  sigset_t previous_{};
};

}  // namespace

std::expected<void, model::Error> check_outputs(const std::vector<fs::path>& outputs,
                                                const std::vector<fs::path>& inputs) {
  std::vector<fs::path> read = inputs;
  for (const auto& path : model::inputs_read()) read.emplace_back(path);
  for (std::size_t i = 0; i < outputs.size(); ++i)
    if (Problem refused = refusal(outputs, i, read); refused.found()) return std::unexpected(failure(refused));
  return {};
}

std::expected<void, model::Error> write_outputs(const std::vector<OutputFile>& files,
                                                const std::vector<fs::path>& inputs) {
  const HoldEndingSignals hold;
  std::vector<fs::path> outputs;
  for (const auto& f : files) outputs.push_back(f.path);
  if (auto checked = check_outputs(outputs, inputs); !checked) return checked;

  PendingFiles written(files.size());
  std::vector<Pending>& pending = written.files;
  for (std::size_t i = 0; i < files.size(); ++i)
    if (Problem failed = write_one(files[i], pending[i]); failed.found()) return std::unexpected(failure(failed));
  for (std::size_t i = 0; i < pending.size(); ++i) {
    if (pending[i].unnamed >= 0) {
      const int error = name_unnamed(pending[i]);
      ::close(std::exchange(pending[i].unnamed, -1));
      if (error != 0)
        return std::unexpected(failure({"output-failed", "cannot replace " + quoted(files[i].path) + " (" + cause(error) + ")",
                                        "check that the folder is writable"}));
    }
    if (pending[i].temporary.empty()) continue;
    if (::rename(pending[i].temporary.c_str(), pending[i].target.c_str()) != 0) {
      const int error = errno;
      return std::unexpected(failure({"output-failed", "cannot replace " + quoted(files[i].path) + " (" + cause(error) + ")",
                                      "check that the folder is writable"}));
    }
    pending[i].temporary.clear();
    sync_folder(pending[i].target);
  }
  return {};
}

std::string file_stem_of(std::string_view name) {
  std::string out;
  for (const char c : name) {
    const auto u = static_cast<unsigned char>(c);
    const bool kept = u >= 0x80 || (u >= '0' && u <= '9') || (u >= 'a' && u <= 'z') || (u >= 'A' && u <= 'Z') ||
                      c == '-' || c == '_' || c == '.';
    out += kept ? c : '_';
  }
  out.erase(0, out.find_first_not_of('.'));
  return out;
}

std::string unsafe_stem(std::string_view stem) {
  if (stem.empty()) return "it is empty";
  if (stem == "." || stem == "..") return "it names a folder";
  if (stem.find_first_of("/\\") != std::string_view::npos) return "it holds a path separator";
  if (std::any_of(stem.begin(), stem.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20; }))
    return "it holds NUL or a control character";
  return {};
}

std::expected<void, model::Error> flush_stdout() {
  errno = 0;
  std::cout.flush();
  const bool stream_failed = !std::cout;
  const bool flush_failed = std::fflush(stdout) != 0 || std::ferror(stdout);
  const int error = errno;
  if (!stream_failed && !flush_failed) return {};
  return std::unexpected(failure({"output-failed",
                                  "cannot write to standard output" +
                                      (error ? " (" + cause(error) + ")" : std::string()) + "; the output is incomplete",
                                  "free space on the disk, or send the output elsewhere"}));
}

}  // namespace mend::io
