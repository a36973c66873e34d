// mend convert CELL [--from auto|fjsp] [--format FORMAT] [-o OUT]: rewrites a cell (native, the authors' or a
// flexible job-shop text file) in the native format (YAML or JSON) or the authors' three files.
#include "activity.hpp"
#include "cell_arguments.hpp"
#include "formats.hpp"
#include "output.hpp"

#include <filesystem>
#include <iostream>
#include <memory>

namespace mend::cli {
namespace {

struct ConvertOptions {
  usecase::CellInput input;
  std::string from = "auto";
  std::string format;
  std::string out;
  std::string stem;
  bool stem_given = false;  // an empty --stem is refused, not taken for none
  bool json = false;
};

// The authors' files are named after the cell: an explicit --stem (the writer refuses one that is not a plain
// file name), else the cell's name, else the input's stem, made safe so that no cell chooses where files go.
std::string authors_stem(const ConvertOptions& o, const model::Cell& cell, const usecase::CellFiles& files) {
  if (o.stem_given) return o.stem;
  if (std::string stem = io::file_stem_of(cell.name); !stem.empty()) return stem;
  if (std::string stem = io::file_stem_of(std::filesystem::path(files.label()).stem().string()); !stem.empty())
    return stem;
  return "cell";
}

// The output format the options ask for; a usage error as its message.
std::expected<CellFormat, std::string> output_format(const ConvertOptions& o) {
  // Without -o the cell goes to standard output, as native YAML unless --format says otherwise.
  auto format = choose_format(o.format, o.out, cell_formats(),
                              o.out.empty() ? std::optional(CellFormat::native_yaml) : std::nullopt);
  if (!format) return std::unexpected(format.error());
  if (*format == CellFormat::authors && o.out.empty())
    return std::unexpected("--format authors writes three files: name their directory with -o DIR");
  if (o.json && o.out.empty()) return std::unexpected("--json reports what was written: name the output with -o OUT");
  if (o.stem_given)
    if (const std::string why = io::unsafe_stem(o.stem); !why.empty())
      return std::unexpected("--stem '" + model::excerpt(o.stem) + "' cannot name files inside '" + o.out + "': " +
                             why + "; give a stem of letters, digits, '-', '_' and '.', or leave --stem out to use "
                             "the cell's name");
  return *format;
}

int run(const ConvertOptions& o, const GlobalOptions& global) {
  auto cells = usecase::cells(o.input, usecase::CellCount::one);
  if (!cells) return report_usage("convert", cells.error().message, o.json);
  auto format = output_format(o);
  if (!format) return report_usage("convert", format.error(), o.json);
  const usecase::CellFiles& files = cells->front();
  const io::InputFormat from = o.from == "fjsp" ? io::InputFormat::fjsp : io::InputFormat::detect;
  if (from == io::InputFormat::fjsp && files.path.empty())
    return report_usage("convert", "--from fjsp reads one flexible job-shop file: name it as CELL instead of "
                                   "--htn/--task-model/--problem", o.json);
  auto loaded = [&] {
    const Activity reading("reading '" + files.label() + "'");
    return usecase::load(files, global.compat, from);
  }();
  if (!loaded) return report_error(files.label(), loaded.error(), o.json);
  const Activity writing("writing '" + (o.out.empty() ? std::string("standard output") : o.out) + "' from '" +
                         files.label() + "'");

  model::Diagnostics warnings = loaded->diagnostics;
  std::vector<std::string> written;
  if (*format == CellFormat::authors) {
    const std::string stem = authors_stem(o, loaded->cell, files);
    // The writer creates the directory once the files' text is made, so a failure before leaves no folder.
    std::error_code ec;
    if (std::filesystem::exists(o.out, ec) && !std::filesystem::is_directory(o.out, ec))
      return report_error(o.out,
                          model::Error{"cannot create the output directory (a file of that name exists); choose "
                                       "another -o DIR",
                                       {},
                                       model::ErrorKind::unreadable},
                          o.json);
    auto lost = io::write_authors(loaded->cell, o.out, stem, loaded->files);
    if (!lost) return report_error(o.out, lost.error(), o.json);
    warnings.append(*lost);
    for (const char* suffix : {"_htn.yaml", "_task_model.yaml", "_problem_description.yaml"})
      written.push_back((std::filesystem::path(o.out) / (stem + suffix)).string());
  } else {
    auto text =
        io::write_native(loaded->cell, *format == CellFormat::native_json ? io::Syntax::json : io::Syntax::yaml);
    if (!text) return report_error(o.out.empty() ? files.label() : o.out, text.error(), o.json);
    if (o.out.empty()) {
      std::cout << *text;
    } else {
      auto w = write_files({{o.out, std::move(*text)}});
      if (!w) return report_error(o.out, w.error(), o.json);
      written.push_back(o.out);
    }
  }
  if (o.json)
    return print_json(report::conversion(files.label(), format_name(cell_formats(), *format), written, warnings), ok);
  print_diagnostics(std::cerr, warnings);
  for (const auto& f : written) std::cerr << "wrote " << f << "\n";
  return ok;
}

const Registration registration{Command{
    "convert",
    [](CLI::App& app, const GlobalOptions& global) -> std::function<int()> {
      app.description("Rewrite a cell as native YAML/JSON or as the authors' three files");
      app.footer(
          "Rewrite a cell in another format: native-yaml or native-json (one file; stdout unless -o), or authors "
          "(the HTN, task model and problem description files in -o DIR; what that format cannot hold is listed "
          "as warnings). The format is --format, else the suffix of -o (.json native-json, .yaml/.yml "
          "native-yaml), else native-yaml on standard output.\n"
          "CELL may be a flexible job-shop (FJSP) text file, such as the Brandimarte, Hurink, Dauzere-Peres and "
          "Paulli, Behnke or Fattahi instances: each job becomes a sequential node, each operation an atomic task "
          "whose agents are its machines. It is recognised by its first character, a digit (every command reads "
          "it so); --from fjsp reads the file as FJSP whatever it starts with.\n"
          "Exit codes: 0 written, 1 the cell has problems (run `mend validate`), 2 unreadable input, unwritable "
          "output or bad usage.");
      auto o = std::make_shared<ConvertOptions>();
      add_cell_arguments(app, o->input, usecase::CellCount::one);
      app.add_option("--from", o->from, "Input format: auto (by content, default) or fjsp (flexible job-shop text)")
          ->check(CLI::IsMember({"auto", "fjsp"}));
      add_format_option(app, o->format, cell_formats(),
                        "Output format: native-yaml, native-json or authors (--to is its older name)", "--format,--to");
      app.add_option("-o,--out,--output", o->out, "Output file (native formats) or directory (authors)");
      app.add_option("--stem", o->stem, "File name stem for --format authors (default: the cell's name)")
          ->each([o](const std::string&) { o->stem_given = true; });
      add_json_flag(app, o->json, "{cell, ok, to, written: [files], diagnostics, exit_code}");
      return [o, &global] { return run(*o, global); };
    },
    30}};

}  // namespace
}  // namespace mend::cli
