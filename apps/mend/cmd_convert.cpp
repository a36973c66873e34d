// mend convert CELL --to FORMAT: rewrites a cell in the native format (YAML or JSON) or the authors' three files.
#include "cell_options.hpp"

#include <filesystem>
#include <iostream>
#include <memory>

namespace mend::cli {
namespace {

struct ConvertOptions {
  CellSource source;
  std::string to;
  std::string out;
  std::string stem;
  bool json = false;
};

// The authors' files are named after the cell: an explicit --stem, else the cell's name, else the input's stem.
std::string authors_stem(const ConvertOptions& o, const model::Cell& cell, const CellRef& ref) {
  if (!o.stem.empty()) return o.stem;
  if (!cell.name.empty()) return cell.name;
  return std::filesystem::path(ref.label).stem().string();
}

int run(const ConvertOptions& o, const GlobalOptions& global) {
  auto refs = cells(o.source, CellArity::one);
  if (!refs) return report_usage("convert", refs.error(), o.json);
  if (o.to == "authors" && o.out.empty())
    return report_usage("convert", "--to authors writes three files: name their directory with -o DIR", o.json);
  if (o.json && o.out.empty())
    return report_usage("convert", "--json reports what was written: name the output with -o OUT", o.json);
  const CellRef& ref = refs->front();
  auto loaded = load(ref, o.source, global);
  if (!loaded) return report_error(ref.label, loaded.error(), o.json);

  model::Diagnostics warnings = loaded->diagnostics;
  std::vector<std::string> written;
  if (o.to == "authors") {
    const std::string stem = authors_stem(o, loaded->cell, *refs->begin());
    std::error_code ec;
    std::filesystem::create_directories(o.out, ec);
    if (ec || !std::filesystem::is_directory(o.out))
      return report_error(o.out,
                          model::Error{"cannot create the output directory (" +
                                           (ec ? ec.message() : std::string("a file of that name exists")) +
                                           "); choose another -o DIR",
                                       {},
                                       model::ErrorKind::unreadable},
                          o.json);
    auto lost = io::write_authors(loaded->cell, o.out, stem);
    if (!lost) return report_error(o.out, lost.error(), o.json);
    warnings.append(*lost);
    for (const char* suffix : {"_htn.yaml", "_task_model.yaml", "_problem_description.yaml"})
      written.push_back((std::filesystem::path(o.out) / (stem + suffix)).string());
  } else {
    const auto syntax = o.to == "native-json" ? io::NativeSyntax::json : io::NativeSyntax::yaml;
    const std::string text = io::write_native(loaded->cell, syntax);
    if (o.out.empty()) {
      std::cout << text;
    } else {
      auto w = write_file(o.out, text);
      if (!w) return report_error(o.out, w.error(), o.json);
      written.push_back(o.out);
    }
  }
  if (o.json) {
    std::cout << dump({{"cell", ref.label},
                       {"ok", true},
                       {"exit_code", static_cast<int>(ok)},
                       {"to", o.to},
                       {"written", written},
                       {"warnings", to_json(warnings)}})
              << "\n";
  } else {
    print_diagnostics(std::cerr, warnings);
    for (const auto& f : written) std::cerr << "wrote " << f << "\n";
  }
  return ok;
}

const Registration registration{Command{
    "convert",
    [](CLI::App& app, const GlobalOptions& global) -> std::function<int()> {
      app.description("Rewrite a cell as native YAML/JSON or as the authors' three files");
      app.footer(
          "Rewrite a cell in another format: native-yaml or native-json (one file; stdout unless -o), or authors "
          "(the HTN, task model and problem description files in -o DIR; what that format cannot hold is listed "
          "as warnings).\n"
          "Exit codes: 0 written, 1 the cell has problems (run `mend validate`), 2 unreadable input, unwritable "
          "output or bad usage.");
      auto o = std::make_shared<ConvertOptions>();
      add_cell_options(app, o->source, CellArity::one);
      app.add_option("--to", o->to, "Output format")
          ->required()
          ->check(CLI::IsMember({"native-yaml", "native-json", "authors"}));
      app.add_option("-o,--output", o->out, "Output file (native formats) or directory (authors)");
      app.add_option("--stem", o->stem, "File name stem for --to authors (default: the cell's name)");
      app.add_flag("--json", o->json, "Print one JSON object: {cell, ok, to, written: [files], warnings}");
      return [o, &global] { return run(*o, global); };
    },
    30}};

}  // namespace
}  // namespace mend::cli
