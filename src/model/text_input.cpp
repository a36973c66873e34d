#include <mend/model/text_input.hpp>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <mutex>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace mend::model {
namespace {

Error unreadable(const std::string& file, std::string code, std::string message, std::string hint,
                 SourceMark mark = {}) {
  Error e;
  e.kind = ErrorKind::unreadable;
  e.message = message;
  if (mark.file.empty()) mark.file = file;
  e.details.error(std::move(code), std::move(message), std::move(mark), {}, std::move(hint));
  return e;
}

std::string shown_name(const std::string& path) { return path == "-" ? std::string("standard input") : path; }

// Closes a descriptor this module opened (never standard input).
struct Descriptor {
  int fd = -1;
  bool owned = false;
  ~Descriptor() {
    if (owned && fd >= 0) ::close(fd);
  }
};

struct InputsRead {
  std::mutex mutex;
  bool kept = false;
  std::vector<std::string> paths;
};

InputsRead& inputs() {
  static InputsRead record;
  return record;
}

}  // namespace

void keep_inputs_read() {
  const std::lock_guard lock(inputs().mutex);
  inputs().kept = true;
}

void note_input_read(const std::string& path) {
  if (path.empty() || path == "-") return;
  auto& record = inputs();
  const std::lock_guard lock(record.mutex);
  if (record.kept && std::find(record.paths.begin(), record.paths.end(), path) == record.paths.end())
    record.paths.push_back(path);
}

std::vector<std::string> inputs_read() {
  const std::lock_guard lock(inputs().mutex);
  return inputs().paths;
}

std::expected<std::string, Error> read_input_text(const std::string& path, std::size_t max_bytes) {
  const std::string name = shown_name(path);
  Descriptor in;
  if (path == "-") {
    in.fd = STDIN_FILENO;
  } else {
    in.fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    in.owned = true;
    if (in.fd < 0) {
      if (errno == ENOENT || errno == ENOTDIR)
        return std::unexpected(unreadable(path, "missing-file", "cannot read '" + name + "': no such file",
                                          "check the path"));
      return std::unexpected(unreadable(path, "unreadable-file",
                                        "cannot open '" + name + "' for reading: " + std::strerror(errno),
                                        "check the file's permissions"));
    }
    note_input_read(path);
  }
  struct stat info{};
  if (::fstat(in.fd, &info) == 0 && S_ISDIR(info.st_mode))
    return std::unexpected(unreadable(path, "not-a-file", "'" + name + "' is a directory, not a file",
                                      "name a file inside it"));
  std::string text;
  // A regular file's size is known up front; devices, pipes and FIFOs are measured as they are read.
  if (S_ISREG(info.st_mode) && static_cast<std::uintmax_t>(info.st_size) <= max_bytes)
    text.reserve(static_cast<std::size_t>(info.st_size));
  char chunk[1 << 16];
  while (true) {
    const ssize_t got = ::read(in.fd, chunk, sizeof chunk);
    if (got < 0) {
      if (errno == EINTR) continue;
      return std::unexpected(unreadable(path, "unreadable-file",
                                        "error while reading '" + name + "': " + std::strerror(errno),
                                        "check the file"));
    }
    if (got == 0) break;
    if (text.size() + static_cast<std::size_t>(got) > max_bytes)
      return std::unexpected(unreadable(path, "too-large",
                                        "'" + name + "' holds more than the limit of " + std::to_string(max_bytes) +
                                            " bytes (reading stopped there)",
                                        "split it into smaller files, or name a regular file"));
    text.append(chunk, static_cast<std::size_t>(got));
  }
  return text;
}

std::size_t first_invalid_utf8(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c < 0x80) {  // the common case, kept fast for large files
      ++i;
      continue;
    }
    const std::size_t len = (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
    if (len == 0 || i + len > s.size()) return i;
    std::uint32_t cp = len == 2 ? c & 0x1F : len == 3 ? c & 0x0F : c & 0x07;
    for (std::size_t k = 1; k < len; ++k) {
      const auto d = static_cast<unsigned char>(s[i + k]);
      if ((d >> 6) != 0x2) return i;
      cp = (cp << 6) | (d & 0x3F);
    }
    // Overlong forms, surrogates and values past U+10FFFF are not UTF-8.
    if ((len == 2 && cp < 0x80) || (len == 3 && cp < 0x800) || (len == 4 && cp < 0x10000) || cp > 0x10FFFF ||
        (cp >= 0xD800 && cp <= 0xDFFF))
      return i;
    i += len;
  }
  return std::string_view::npos;
}

std::optional<ControlCharacter> first_control_character(std::string_view text, std::string_view allowed) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    unsigned code = c;
    if (c == 0xC2 && i + 1 < text.size()) code = static_cast<unsigned char>(text[i + 1]);  // U+0080-U+00BF
    const bool control = code < 0x20 || code == 0x7F || (c == 0xC2 && code >= 0x80 && code <= 0x9F);
    if (control && !(code < 0x80 && allowed.find(static_cast<char>(code)) != std::string_view::npos))
      return ControlCharacter{i, code};
  }
  return std::nullopt;
}

std::optional<std::string> free_text_problem(std::string_view text, bool lines) {
  char hex[8];
  if (const std::size_t bad = first_invalid_utf8(text); bad != std::string_view::npos) {
    std::snprintf(hex, sizeof hex, "%02x", static_cast<unsigned>(static_cast<unsigned char>(text[bad])));
    return "is not UTF-8 (byte 0x" + std::string(hex) + " at byte offset " + std::to_string(bad) + ")";
  }
  if (const auto control = first_control_character(text, lines ? "\t\n" : "\t")) {
    std::snprintf(hex, sizeof hex, "%04X", control->code);
    return "holds the control character U+" + std::string(hex) + " at byte offset " + std::to_string(control->offset);
  }
  return std::nullopt;
}

SourceMark mark_at(std::string_view text, std::size_t offset, const std::string& file) {
  SourceMark m{file, 1, 1};
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++m.line;
      m.column = 1;
    } else {
      ++m.column;
    }
  }
  return m;
}

std::optional<Error> plain_text_error(std::string_view text, const std::string& file) {
  if (const std::size_t bad = first_invalid_utf8(text); bad != std::string_view::npos) {
    char hex[8];
    std::snprintf(hex, sizeof hex, "%02x", static_cast<unsigned>(static_cast<unsigned char>(text[bad])));
    return unreadable(file, "not-utf8",
                      "the text is not UTF-8 (byte 0x" + std::string(hex) + " at byte offset " + std::to_string(bad) +
                          ")",
                      "save the file as UTF-8", mark_at(text, bad, file));
  }
  // yaml-cpp stops at a NUL as if the text ended there and then reports a wrong place: refuse it first.
  if (const std::size_t nul = text.find('\0'); nul != std::string_view::npos)
    return unreadable(file, "nul-byte", "the text holds a NUL byte (byte offset " + std::to_string(nul) + ")",
                      "remove the NUL byte; the file must be plain UTF-8 text", mark_at(text, nul, file));
  return std::nullopt;
}

}  // namespace mend::model
