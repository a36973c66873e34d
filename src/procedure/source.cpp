#include <mend/procedure/source.hpp>
#include <mend/procedure/syntax.hpp>
#include <mend/model/text_input.hpp>


namespace mend::procedure {
namespace {

model::Error unreadable(std::string message) {
  model::Error e;
  e.kind = model::ErrorKind::unreadable;
  e.message = std::move(message);
  return e;
}

}  // namespace

std::expected<std::string, model::Error> read_source_text(const std::string& path) {
  return model::read_input_text(path, InputLimits::max_bytes);
}

std::expected<std::vector<Procedure>, model::Error> read_procedures(const std::string& path,
                                                                    const SourceOptions& options,
                                                                    Extraction* extraction) {
  auto text = read_source_text(path);
  if (!text) return std::unexpected(text.error());
  std::vector<Procedure> found;
  if (options.from == "raw") {
    auto x = extract(*text, path);
    if (x.procedures.empty()) {
      model::Error e = unreadable(path + ": no procedure found in the answer");
      for (const auto& s : x.skipped)
        e.details.error("skipped",
                        "skipped lines " + std::to_string(s.first_line) + "-" + std::to_string(s.last_line) + ": " +
                            s.reason,
                        {path, s.first_line, 0}, {}, "");
      return std::unexpected(e);
    }
    found = x.procedures;
    if (extraction) *extraction = std::move(x);
  } else {
    const auto syntax = options.from == "auto" ? detect_syntax(*text) : parse_syntax(options.from);
    if (!syntax)
      return std::unexpected(unreadable("unknown procedure syntax '" + options.from +
                                        "' (use auto, code, tree, ops or raw)"));
    auto parsed = parse(*text, *syntax, {path});
    if (!parsed) return std::unexpected(parsed.error());
    found = std::move(*parsed);
  }
  if (!options.name.empty()) {
    std::vector<Procedure> chosen;
    for (auto& p : found)
      if (p.name == options.name) chosen.push_back(std::move(p));
    if (chosen.empty()) return std::unexpected(unreadable(path + ": no procedure named '" + options.name + "'"));
    found = std::move(chosen);
  }
  return found;
}

}  // namespace mend::procedure
