#pragma once
// Input text as every reader takes it in: read with its size limit enforced while reading, whatever the file
// is (regular file, device, pipe, FIFO, standard input), and checked to be UTF-8 before any parser sees it.
#include <mend/model/diagnostic.hpp>

#include <cstddef>
#include <expected>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mend::model {

// Reads the whole of `path` ("-" is standard input), refusing it as soon as it holds more than `max_bytes`.
// Errors are `unreadable` and name the file: missing (code missing-file), a directory (not-a-file), not
// openable or failing while read (unreadable-file), over the limit (too-large).
std::expected<std::string, Error> read_input_text(const std::string& path, std::size_t max_bytes);

// The files a command has read, kept once its front end asks for it (keep_inputs_read, at the start of a
// command): every file read_input_text opened, and those other readers note (the repository's database), so
// that no output replaces one of them (io::write_outputs), however the command came to read it (an authors'
// HTN read beside its problem description, a cell a suite names). Standard input is not a file.
void keep_inputs_read();
void note_input_read(const std::string& path);
[[nodiscard]] std::vector<std::string> inputs_read();

// Offset of the first byte that is not well-formed UTF-8 (overlong forms, surrogates and values past
// U+10FFFF included), or npos when the whole text is UTF-8.
[[nodiscard]] std::size_t first_invalid_utf8(std::string_view text);

// The first control character (U+0000-U+001F, U+007F, U+0080-U+009F) of UTF-8 text that is not one of
// `allowed` (ASCII characters such as "\t\n"): its byte offset and code point.
struct ControlCharacter {
  std::size_t offset = 0;
  unsigned code = 0;
};
[[nodiscard]] std::optional<ControlCharacter> first_control_character(std::string_view text,
                                                                      std::string_view allowed = {});

// What keeps a short free text (a name, a reason, an instruction) from being stored and written back into a
// file mend reads: not UTF-8, or a control character other than a tab (and a line break, with `lines`).
// "is not UTF-8 (byte 0xff at byte offset 3)", "holds the control character U+001B at byte offset 5"; nullopt
// when the text is fine.
[[nodiscard]] std::optional<std::string> free_text_problem(std::string_view text, bool lines);

// The error for `text` when it is not plain text: `not-utf8` when it is not UTF-8, `nul-byte` when it holds a
// NUL (mark: the offending byte's line and column in `file`).
[[nodiscard]] std::optional<Error> plain_text_error(std::string_view text, const std::string& file);

// 1-based line and column of a byte offset of `text`, for messages.
[[nodiscard]] SourceMark mark_at(std::string_view text, std::size_t offset, const std::string& file);

}  // namespace mend::model
