#include <mend/generate/example.hpp>
#include <mend/procedure/source.hpp>
#include <mend/procedure/syntax.hpp>

#include <filesystem>

namespace mend::generate {

Example make_example(const procedure::Procedure& procedure, std::string cell, std::string source, std::string id) {
  return {std::move(id), std::move(cell), procedure.contingency, procedure::print_code({procedure}),
          std::move(source)};
}

std::expected<procedure::Procedure, model::Error> parse_example(const Example& example) {
  auto parsed = procedure::parse_code(example.code, {"example " + example.id});
  if (!parsed) {
    model::Error e = parsed.error();
    e.message = "example " + example.id + ": " + e.message;
    return std::unexpected(std::move(e));
  }
  if (parsed->size() != 1) {
    model::Error e;
    e.kind = model::ErrorKind::unreadable;
    e.message = "example " + example.id + " holds " + std::to_string(parsed->size()) +
                " procedures; an example is exactly one procedure";
    return std::unexpected(std::move(e));
  }
  procedure::Procedure p = std::move(parsed->front());
  // The example's record is authoritative for what it answers (the repository may hold more than the header).
  if (!example.contingency.empty()) p.contingency = example.contingency;
  return p;
}

std::expected<std::vector<Example>, model::Error> read_examples(const std::string& path, const std::string& cell,
                                                                const std::string& source) {
  auto procedures = procedure::read_procedures(path);
  if (!procedures) return std::unexpected(procedures.error());
  const std::string stem = std::filesystem::path(path).stem().string();
  std::vector<Example> examples;
  for (const auto& p : *procedures) examples.push_back(make_example(p, cell, source, stem + "/" + p.name));
  return examples;
}

}  // namespace mend::generate
