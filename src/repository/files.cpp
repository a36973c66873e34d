#include <mend/repository/files.hpp>

#include <mend/procedure/source.hpp>
#include <mend/procedure/syntax.hpp>

#include <string_view>

namespace mend::repository {
namespace {

constexpr std::string_view header_prefix = "# repository.";

std::string quote_value(std::string_view value) {
  std::string out = "\"";
  for (char c : value) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') out += "\\n";
    else if (c == '\r') out += "\\r";
    else out += c;
  }
  return out + "\"";
}

// The value after `key:`, unquoted; nullopt when the quotes are malformed.
std::optional<std::string> header_value(std::string_view raw) {
  while (!raw.empty() && (raw.back() == ' ' || raw.back() == '\r')) raw.remove_suffix(1);
  if (raw.empty() || raw.front() != '"') return std::string(raw);
  std::string out;
  for (std::size_t i = 1; i < raw.size(); ++i) {
    if (raw[i] == '"') return i + 1 == raw.size() ? std::optional(out) : std::nullopt;
    if (raw[i] == '\\' && i + 1 < raw.size()) {
      const char next = raw[++i];
      out += next == 'n' ? '\n' : next == 'r' ? '\r' : next;
    } else {
      out += raw[i];
    }
  }
  return std::nullopt;
}

model::Error header_error(const std::string& path, int line, std::string message, std::string hint) {
  model::Error e{path + ":" + std::to_string(line) + ": " + message, {}, model::ErrorKind::unreadable};
  e.details.error("repository-header", std::move(message), {path, line, 1}, {}, std::move(hint));
  return e;
}

struct Header {
  int line = 0;
  std::string cell;
  std::optional<Source> source;
};

// The header lines of the text, grouped by the `def` that follows them (in file order).
std::expected<std::vector<Header>, model::Error> headers(std::string_view text, const std::string& path) {
  std::vector<Header> out(1);
  int line = 0;
  for (std::size_t start = 0; start <= text.size();) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view l = text.substr(start, end - start);
    ++line;
    start = end + 1;
    if (l.starts_with("def ")) {
      out.back().line = line;
      out.emplace_back();
      continue;
    }
    if (!l.starts_with(header_prefix)) continue;
    const std::string_view body = l.substr(header_prefix.size());
    const std::size_t colon = body.find(':');
    if (colon == std::string_view::npos) continue;
    const std::string_view key = body.substr(0, colon);
    std::string_view raw = body.substr(colon + 1);
    while (!raw.empty() && raw.front() == ' ') raw.remove_prefix(1);
    auto value = header_value(raw);
    if (!value)
      return std::unexpected(header_error(path, line, "the quoted value of `repository." + std::string(key) + "` is malformed",
                                          "write one quoted string, with \\\" for a quote inside"));
    if (key == "cell") {
      out.back().cell = std::move(*value);
    } else if (key == "source") {
      out.back().source = parse_source(*value);
      if (!out.back().source)
        return std::unexpected(header_error(path, line, "unknown source '" + model::excerpt(*value) + "'",
                                            "use one of " + source_names()));
    }
  }
  out.pop_back();  // what follows the last def describes nothing
  return out;
}

}  // namespace

std::expected<std::vector<FileProcedure>, model::Error> read_procedure_file(const std::string& path) {
  auto text = procedure::read_source_text(path);
  if (!text) return std::unexpected(text.error());
  const auto syntax = procedure::detect_syntax(*text);
  auto parsed = procedure::parse(*text, syntax, {path});
  if (!parsed) return std::unexpected(parsed.error());
  std::vector<Header> found;
  if (syntax == procedure::Syntax::code) {
    auto h = headers(*text, path);
    if (!h) return std::unexpected(h.error());
    found = std::move(*h);
  }
  std::vector<FileProcedure> out;
  for (auto& p : *parsed) {
    FileProcedure f{std::move(p), {}, {}};
    for (const auto& h : found)
      if (h.line == f.procedure.mark.line) {
        f.cell = h.cell;
        f.source = h.source;
      }
    out.push_back(std::move(f));
  }
  return out;
}

std::string write_procedure_file(const std::vector<Entry>& entries) {
  std::string out;
  for (const auto& e : entries) {
    if (!out.empty()) out += "\n";
    out += "# repository.id: " + std::to_string(e.id) + "\n";
    out += "# repository.cell: " + quote_value(e.cell) + "\n";
    out += "# repository.source: " + std::string(to_string(e.source)) + "\n";
    out += "# repository.status: " + std::string(to_string(e.status)) + "\n";
    if (e.review) {
      out += "# repository.reviewer: " + quote_value(e.review->reviewer) + "\n";
      out += "# repository.reason: " + quote_value(e.review->reason) + "\n";
      out += "# repository.reviewed: " + e.review->time + "\n";
      // Informative, like the status: an import is reviewed anew.
      if (e.review->simulated) out += "# repository.review: simulated\n";
    }
    if (e.edits) out += "# repository.edits: " + std::to_string(*e.edits) + "\n";
    out += e.code;
  }
  return out;
}

}  // namespace mend::repository
