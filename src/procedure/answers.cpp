#include <mend/procedure/answers.hpp>

#include <cctype>

namespace mend::procedure {

std::string note_kind(std::string_view note) {
  if (note.starts_with("line ")) {  // "line 7: ..." is where, not what
    const auto colon = note.find(": ");
    if (colon != std::string_view::npos) note.remove_prefix(colon + 2);
  }
  std::string out;
  bool quoted = false;
  for (char ch : note) {
    if (ch == '`') {
      if (!quoted) out += "`_`";
      quoted = !quoted;
    } else if (quoted) {
      continue;
    } else if (std::isdigit(static_cast<unsigned char>(ch))) {
      if (out.empty() || out.back() != 'N') out += 'N';
    } else {
      out += ch;
    }
  }
  return out;
}

AnswerCheck check_answers(std::string_view text, const std::string& file, const model::Cell& cell,
                          const ValidateOptions& options) {
  AnswerCheck out;
  out.extraction = extract(text, file);
  for (const auto& note : out.extraction.notes) ++out.repairs[note_kind(note)];
  for (const auto& s : out.extraction.skipped) ++out.skipped[note_kind(s.reason)];
  for (const Procedure& p : out.extraction.procedures) {
    model::Diagnostics found = validate(p, cell, nullptr, options);
    std::map<std::string, std::size_t> codes;
    for (const auto& d : found.items) {
      if (d.severity == model::Severity::error) codes[d.code] += d.count;
      else out.warnings[d.code] += d.count;
    }
    for (const auto& [code, n] : codes) {
      out.errors[code] += n;
      ++out.procedures_with[code];
    }
    out.valid += codes.empty() ? 1 : 0;
    out.found.push_back(std::move(found));
  }
  return out;
}

}  // namespace mend::procedure
