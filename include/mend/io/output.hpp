#pragma once
// Writing results without losing data. Every file a front end writes goes through write_outputs: the text
// goes to a temporary file beside the target, is flushed and synced to disk, and only then renamed over the
// target, so a write that fails (a full disk, a file-size limit) leaves the previous target as it was and
// no half-written file. An output that would replace one of the command's inputs is refused: those given,
// and every file the command has read (model::inputs_read). While the files are written, Ctrl-C and the
// other signals that end a command wait: they take effect once every file is whole.
#include <mend/model/diagnostic.hpp>

#include <expected>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace mend::io {

struct OutputFile {
  std::filesystem::path path;
  std::string text;
};

// Writes every file. Refused before anything is written: an output that is one of `inputs` or of the files
// read (model::inputs_read) (the same file by device and inode, or the same canonical path; empty paths and
// "-" are skipped), two outputs naming the same file, an output that is a directory. Every temporary is written and synced before the first rename,
// so a failed write changes no target. A target that exists and is not a regular file (/dev/null, a pipe)
// is written in place. Errors are of kind `unreadable` and name the file, the cause and what to do.
[[nodiscard]] std::expected<void, model::Error> write_outputs(const std::vector<OutputFile>& files,
                                                              const std::vector<std::filesystem::path>& inputs);

// The refusals of write_outputs alone, before anything is written: for outputs written another way too (a
// run's trace, written line by line as the run goes on).
[[nodiscard]] std::expected<void, model::Error> check_outputs(const std::vector<std::filesystem::path>& outputs,
                                                              const std::vector<std::filesystem::path>& inputs);

// Names taken from data (a cell's name) become file names only through these, so that no input can choose
// where a file goes. file_stem_of keeps ASCII letters, digits, '-', '_', '.' and non-ASCII characters, turns
// every other byte (separators, NUL, spaces, control characters) into '_' and drops leading dots; empty when
// nothing is left. unsafe_stem says why a stem cannot name a file inside a folder (empty, "." or "..", a
// separator, NUL or a control character), empty when it can.
[[nodiscard]] std::string file_stem_of(std::string_view name);
[[nodiscard]] std::string unsafe_stem(std::string_view stem);

// Flushes standard output and reports whether everything written to it arrived (a full disk, /dev/full
// and a closed descriptor make it fail). A front end calls it once, after its last output.
[[nodiscard]] std::expected<void, model::Error> flush_stdout();

}  // namespace mend::io
