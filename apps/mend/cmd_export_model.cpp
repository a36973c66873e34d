// mend export-model CELL [--format minizinc|lp]: the same scheduling problem for other solvers.
#include "activity.hpp"
#include "cell_arguments.hpp"
#include "formats.hpp"
#include "output.hpp"

#include <mend/export/model_export.hpp>
#include <mend/model/number.hpp>
#include <mend/schedule/products.hpp>

#include <iostream>

namespace mend::cli {
namespace {

struct ExportArgs {
  usecase::CellInput input;
  std::string format;
  int products = 0;
  std::string out;
};

const FormatTable<exporter::ModelFormat>& model_formats() {
  static const FormatTable<exporter::ModelFormat> table{
      {{"minizinc", exporter::ModelFormat::minizinc}, {"lp", exporter::ModelFormat::lp}},
      {{".mzn", exporter::ModelFormat::minizinc}, {".lp", exporter::ModelFormat::lp}}};
  return table;
}

int run_export(const ExportArgs& args, const GlobalOptions& global) {
  auto cells = usecase::cells(args.input, usecase::CellCount::one);
  if (!cells) return report_usage("export-model", cells.error().message, false);
  auto format = choose_format(args.format, args.out, model_formats(), exporter::ModelFormat::minizinc);
  if (!format) return report_usage("export-model", format.error(), false);
  const usecase::CellFiles& files = cells->front();
  auto loaded = [&] {
    const Activity reading("reading '" + files.label() + "'");
    return usecase::load(files, global.compat);
  }();
  if (!loaded) return report_error(files.label(), loaded.error(), false);
  const Activity writing("writing '" + (args.out.empty() ? std::string("standard output") : args.out) +
                         "', the model of '" + files.label() + "'");
  model::Cell cell = std::move(loaded->cell);
  if (args.products > 0) {
    auto many = schedule::replicate_products(cell, args.products);
    if (!many) return report_usage("export-model", many.error().message, false);
    cell = std::move(*many);
  }
  auto model = exporter::export_model(cell, *format);
  if (!model) return report_error(files.label(), model.error(), false);
  if (args.out.empty()) {
    std::cout << model->text;
    return Exit::ok;
  }
  if (auto written = write_files({{args.out, model->text}}); !written)
    return report_error(args.out, written.error(), false);
  std::cerr << "wrote " << args.out << " (" << format_name(model_formats(), *format) << ", "
            << cell.atomic_tasks().size() << " tasks, " << cell.agents.size() << " agents"
            << (*format == exporter::ModelFormat::minizinc ? ", time unit " + model::format_number(model->time_unit_s) + " s"
                                                           : std::string())
            << ")\n";
  return Exit::ok;
}

const Registration registration{Command{
    "export-model",
    [](CLI::App& app, const GlobalOptions& global) -> std::function<int()> {
      app.description(
          "Write the cell's scheduling problem (minimum makespan under the scheduling rules of docs/semantics.md, "
          "planned from the start) as a MiniZinc model (span formulation; e.g. `minizinc --solver gecode "
          "model.mzn`) or CPLEX-LP text (a MILP for CBC, GLPK, HiGHS...). The format is --format, else the suffix of -o (.mzn, .lp), else minizinc. "
          "Exit 0 written, 1 the cell cannot be exported, 2 bad usage or input.");
      auto args = std::make_shared<ExportArgs>();
      add_cell_arguments(app, args->input, usecase::CellCount::one);
      add_format_option(app, args->format, model_formats(), "minizinc or lp");
      app.add_option("--products", args->products, "N copies with the authors' multi-product convention")
          ->check(CLI::Range(1, 100000));
      app.add_option("-o,--out", args->out, "Output file (default: standard output)");
      return [args, &global] { return run_export(*args, global); };
    },
    35}};

}  // namespace
}  // namespace mend::cli
