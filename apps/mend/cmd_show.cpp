// mend show CELL: the HTN as an indented tree (kinds, capable agents and durations), then a summary line.
#include "cell_arguments.hpp"
#include "output.hpp"

#include <mend/io/state_io.hpp>
#include <mend/model/number.hpp>
#include <mend/model/summary.hpp>
#include <mend/report/text.hpp>
#include <mend/schedule/bounds.hpp>

#include <iostream>
#include <memory>
#include <optional>

namespace mend::cli {
namespace {

struct ShowOptions {
  usecase::CellInput input;
  bool json = false;
  bool summary_only = false;
  int max_depth = -1;  // -1: the whole tree
  std::string state;   // execution-state file: task states are shown beside the tasks
};

std::string duration_text(const model::Duration& d) {
  using K = model::Duration::Kind;
  const std::string a = model::format_number(d.a);
  const std::string b = model::format_number(d.b);
  switch (d.kind) {
    case K::deterministic: return a + " s";
    case K::uniform: return "uniform(" + a + ", " + b + ") s";
    case K::normal: return "normal(" + a + ", " + b + ") s";
    case K::lognormal: return "lognormal(" + a + ", " + b + ") s";
  }
  return a + " s";
}

std::string capabilities_text(const model::Cell& cell, const model::Node& n) {
  std::string out;
  for (const model::Capability& c : n.capabilities) {
    if (!out.empty()) out += ", ";
    out += c.agent.valid() && c.agent.index() < cell.agents.size() ? cell.agent(c.agent).name : "?";
    out += " " + (c.duration ? duration_text(*c.duration) : std::string("(no duration)"));
  }
  return out;
}

void print_tree(std::ostream& out, const model::Cell& cell, int max_depth, const model::ExecutionState* state) {
  const auto order = cell.preorder();
  const auto depth = report::node_depths(cell, order);
  for (model::NodeId id : order) {
    const model::Node& n = cell.node(id);
    const int d = depth[id.index()];
    if (max_depth >= 0 && d > max_depth) continue;
    out << std::string(static_cast<std::size_t>(d) * 2, ' ') << n.name;
    if (n.kind == model::NodeKind::atomic) {
      out << "  [" << capabilities_text(cell, n) << "]";
      if (state) out << "  " << report::task_status_text(cell, *state, id);
    } else {
      out << "  (" << model::to_string(n.kind) << ", " << n.children.size() << " children)";
    }
    out << "\n";
  }
}

int run(const ShowOptions& o, const GlobalOptions& global) {
  auto cells = usecase::cells(o.input, usecase::CellCount::one);
  if (!cells) return report_usage("show", cells.error().message, o.json);
  const usecase::CellFiles& files = cells->front();
  auto loaded = usecase::load(files, global.compat);
  if (!loaded) return report_error(files.label(), loaded.error(), o.json);
  const model::Cell& cell = loaded->cell;
  std::optional<model::ExecutionState> state;
  if (!o.state.empty()) {
    auto read = io::read_state(o.state, cell);
    if (!read) return report_error(o.state, read.error(), o.json);
    state = std::move(*read);
  }
  const model::ExecutionState* shown_state = state ? &*state : nullptr;

  model::Summary summary = model::summarize(cell);
  summary.critical_path = schedule::critical_path_length(cell);
  if (o.json)
    return print_json(report::cell(files.label(), cell, summary, loaded->diagnostics,
                                   {.tree = !o.summary_only, .max_depth = o.max_depth, .state = shown_state}),
                      ok);
  // The tree is what was asked for; the warnings themselves are `mend validate`'s job.
  if (const auto n = loaded->diagnostics.warning_count(); n > 0)
    std::cerr << files.label() << ": " << n << (n == 1 ? " warning" : " warnings")
              << " while reading (`mend validate` lists them)\n";
  if (!o.summary_only) {
    print_tree(std::cout, cell, o.max_depth, shown_state);
    std::cout << "\n";
  }
  if (state) {
    std::cout << "state: now " << model::format_number(state->now) << " s; " << report::task_counts_text(cell, *state);
    for (const model::Unavailability& u : state->unavailable)
      std::cout << "; " << cell.agent(u.agent).name << " away from " << model::format_number(u.from) << " s"
                << (u.until ? " until " + model::format_number(*u.until) + " s" : std::string(", return unknown"));
    std::cout << "\n";
  }
  std::cout << (cell.name.empty() ? files.label() : cell.name) << ": " << model::summary_line(summary) << "\n";
  return ok;
}

const Registration registration{Command{
    "show",
    [](CLI::App& app, const GlobalOptions& global) -> std::function<int()> {
      app.description("Print a cell's HTN tree and a summary line (counts, durations, critical path)");
      app.footer(
          "Print a cell's HTN as a tree (node kinds; for each task its capable agents and durations), then one "
          "summary line: nodes, atomic and internal by kind, agents by kind, parts, stations, sum of durations "
          "(fastest agent per task), critical path.\n"
          "Exit codes: 0 shown, 1 the cell has problems (run `mend validate`), 2 unreadable input or bad usage.");
      auto o = std::make_shared<ShowOptions>();
      add_cell_arguments(app, o->input, usecase::CellCount::one);
      add_json_flag(app, o->json, "{cell, name, ok, summary, agents, nodes (pre-order, with depth, path, parent, "
                                   "capable agents), state, diagnostics, exit_code}");
      app.add_flag("-s,--summary", o->summary_only, "Print only the summary line");
      app.add_option("--depth", o->max_depth, "Show the tree down to this depth only (root = 0)")
          ->check(CLI::NonNegativeNumber);
      app.add_option("--state", o->state,
                     "Execution-state file (docs/state-format.md): show each task's status and the agents away");
      return [o, &global] { return run(*o, global); };
    },
    20}};

}  // namespace
}  // namespace mend::cli
