#include <mend/export/model_export.hpp>

#include <mend/model/number.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace mend::exporter {
namespace {

using model::NodeId;
using model::NodeKind;

// The problem in index form, shared by both writers.
struct Problem {
  std::vector<NodeId> tasks;                   // index t (0-based)
  std::vector<std::vector<double>> duration;   // [t][a] seconds, < 0 = not capable
  std::vector<NodeId> composites;              // index c: composite nodes holding at least one task
  std::vector<int> task_of, composite_of;      // node index -> t / c, or -1
  double horizon = 0;                          // sum of each task's longest duration: no schedule needs more
  // A child of a composite as a span: a task (leaf) or a composite, with the leaves under it.
  struct Child {
    bool leaf = true;
    int index = 0;
    std::vector<int> leaves;
  };
  std::vector<std::vector<Child>> children;  // [c]
};

std::expected<Problem, model::Error> build(const model::Cell& cell) {
  Problem p;
  p.task_of.assign(cell.nodes.size(), -1);
  p.composite_of.assign(cell.nodes.size(), -1);
  model::Diagnostics problems;
  for (NodeId id : cell.preorder()) {
    const auto& node = cell.node(id);
    if (node.kind == NodeKind::atomic) {
      std::vector<double> row(cell.agents.size(), -1);
      double longest = -1;
      bool out_of_range = false;
      for (const auto& c : node.capabilities)
        if (c.agent.valid() && c.agent.index() < row.size() && c.duration) {
          const double mean = c.duration->mean();
          if (auto problem = model::time_range_problem(mean)) {
            problems.error("time-out-of-range", "task '" + node.name + "': a duration is " +
                                                    model::format_number(mean) + " s: " + *problem,
                           c.mark.known() ? c.mark : node.mark, cell.path(id), model::time_range_hint());
            out_of_range = true;
            continue;
          }
          row[c.agent.index()] = mean;
          longest = std::max(longest, mean);
        }
      if (longest < 0 && !out_of_range)
        problems.error("no-capable-agent", "task '" + node.name + "' has no capable agent with a duration", node.mark,
                       cell.path(id), "give the task model an agent and a duration for it");
      p.task_of[id.index()] = static_cast<int>(p.tasks.size());
      p.tasks.push_back(id);
      p.duration.push_back(std::move(row));
      p.horizon += std::max(0.0, longest);
    } else if (!cell.atomic_tasks(id).empty()) {
      p.composite_of[id.index()] = static_cast<int>(p.composites.size());
      p.composites.push_back(id);
    }
  }
  // Every time of the model, in its finest unit (1 ms), must stay an exact integer for the solvers (MiniZinc
  // reads 64-bit integers, LP solvers doubles), and the LP's big M is three times the horizon.
  constexpr double max_exact_ticks = 9007199254740992.0;  // 2^53
  if (!problems.has_errors() && 3 * p.horizon / 0.001 > max_exact_ticks)
    problems.error("horizon-too-long",
                   "the sum of the tasks' longest durations, " + model::format_number(p.horizon) +
                       " s, is too long for an exact model (at most " +
                       model::format_number(max_exact_ticks * 0.001 / 3) + " s)",
                   {}, {}, "export fewer or shorter tasks");
  if (problems.has_errors()) {
    model::Error e;
    e.message = "the cell cannot be exported: " + problems.items.front().message;
    e.details = std::move(problems);
    return std::unexpected(std::move(e));
  }
  p.children.resize(p.composites.size());
  for (std::size_t c = 0; c < p.composites.size(); ++c)
    for (NodeId child : cell.node(p.composites[c]).children) {
      Problem::Child ch;
      if (p.task_of[child.index()] >= 0) {
        ch.index = p.task_of[child.index()];
        ch.leaves = {ch.index};
      } else if (p.composite_of[child.index()] >= 0) {
        ch.leaf = false;
        ch.index = p.composite_of[child.index()];
        for (NodeId t : cell.atomic_tasks(child)) ch.leaves.push_back(p.task_of[t.index()]);
      } else {
        continue;  // an empty composite constrains nothing
      }
      p.children[c].push_back(std::move(ch));
    }
  return p;
}

// The coarsest of 1, 0.1, 0.01, 0.001 s in which every duration is a whole number.
std::optional<double> time_unit(const Problem& p) {
  for (double unit : {1.0, 0.1, 0.01, 0.001}) {
    bool exact = true;
    for (const auto& row : p.duration)
      for (double d : row)
        if (d >= 0 && std::abs(d / unit - std::round(d / unit)) > 1e-6) exact = false;
    if (exact) return unit;
  }
  return std::nullopt;
}

std::string mzn_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c == '\n' ? ' ' : c;
  }
  return out + "\"";
}


// The pairs of tasks under different children of an independent node; with `leaf_children` false, not
// the pairs of two children that are tasks themselves (the MiniZinc model puts those in one cumulative).
template <class Pair>
void for_each_independent_pair(const model::Cell& cell, const Problem& p, bool leaf_children, Pair pair) {
  for (std::size_t c = 0; c < p.composites.size(); ++c) {
    if (cell.node(p.composites[c]).kind != NodeKind::independent) continue;
    const auto& ch = p.children[c];
    for (std::size_t x = 0; x < ch.size(); ++x)
      for (std::size_t y = x + 1; y < ch.size(); ++y)
        if (leaf_children || !ch[x].leaf || !ch[y].leaf)
          for (int i : ch[x].leaves)
          for (int j : ch[y].leaves) pair(std::min(i, j), std::max(i, j));
  }
}

std::string minizinc(const model::Cell& cell, const Problem& p, double unit) {
  const std::size_t n = p.tasks.size(), m = cell.agents.size();
  auto ticks = [&](double seconds) { return static_cast<long long>(std::llround(seconds / unit)); };
  std::ostringstream o;
  o << "% mend export-model: cell '" << cell.name << "', " << n << " atomic tasks, " << m
    << " agents. Times are integers in units of " << model::format_number(unit) << " s.\n"
    << "% Semantics: the children of a sequential node run one after another; tasks under different children\n"
    << "% of an independent node never overlap (any order, interleaving allowed); parallel children are free;\n"
    << "% each task runs without a break on one capable agent for that agent's duration, one task at a time\n"
    << "% per agent; the makespan (end of the last task) is minimised.\n"
    << "include \"cumulative.mzn\";\n\n";
  o << "int: n = " << n << ";\nint: m = " << m << ";\n";
  o << "array[1..n] of string: task_name = [";
  for (std::size_t t = 0; t < n; ++t) o << (t ? ", " : "") << mzn_string(cell.node(p.tasks[t]).name);
  o << "];\narray[1..m] of string: agent_name = [";
  for (std::size_t a = 0; a < m; ++a) o << (a ? ", " : "") << mzn_string(cell.agents[a].name);
  o << "];\n% dur[t, a] = duration of task t on agent a; -1 = agent a cannot do task t\n";
  o << "array[1..n, 1..m] of int: dur = [|";
  for (std::size_t t = 0; t < n; ++t) {
    for (std::size_t a = 0; a < m; ++a)
      o << (a ? ", " : " ") << (p.duration[t][a] < 0 ? -1 : ticks(p.duration[t][a]));
    o << (t + 1 < n ? "\n  |" : " |];\n");
  }
  if (n == 0) o << "|];\n";
  o << "int: horizon = " << ticks(p.horizon) << ";\n\n";
  o << "array[1..n] of var 0..horizon: s;  % start\n"
    << "array[1..n] of var 1..m: agent;\n"
    << "constraint forall(t in 1..n)(dur[t, agent[t]] >= 0);\n"
    << "array[1..n] of var 0..horizon: d = [dur[t, agent[t]] | t in 1..n];\n"
    << "array[1..n] of var 0..horizon: e = [s[t] + d[t] | t in 1..n];  % end\n"
    << "% One task at a time per agent: per agent, an optional interval for each task it can do, present\n"
    << "% (height 1) only on the agent that does it.\n";
  o << "array[1..m] of set of int: capable = [";
  for (std::size_t a = 0; a < m; ++a) {
    o << (a ? ", " : "") << "{";
    bool first = true;
    for (std::size_t t = 0; t < n; ++t)
      if (p.duration[t][a] >= 0) {
        o << (first ? "" : ", ") << t + 1;
        first = false;
      }
    o << "}";
  }
  o << "];\n"
    << "constraint forall(a in 1..m)(cumulative([s[t] | t in capable[a]], [dur[t, a] | t in capable[a]], "
       "[bool2int(agent[t] == a) | t in capable[a]], 1));\n";
  // Redundant: all agents together, and each kind of agent for the tasks only that kind can do.
  o << "% redundant: at most m tasks at a time, and per kind of agent as many as it has agents\n"
    << "constraint cumulative(s, d, [1 | t in 1..n], m);\n";
  for (const auto kind : {model::AgentKind::human, model::AgentKind::robot, model::AgentKind::mobile}) {
    std::size_t agents = 0;
    for (const auto& agent : cell.agents) agents += agent.kind == kind;
    std::vector<std::size_t> only;
    for (std::size_t t = 0; t < n && agents > 0; ++t) {
      bool all = true;
      for (std::size_t a = 0; a < m; ++a)
        if (p.duration[t][a] >= 0 && cell.agents[a].kind != kind) all = false;
      if (all) only.push_back(t + 1);
    }
    if (only.size() < 2 || agents >= only.size()) continue;
    o << "constraint cumulative([s[t] | t in {";
    for (std::size_t i = 0; i < only.size(); ++i) o << (i ? ", " : "") << only[i];
    o << "}], [d[t] | t in {";
    for (std::size_t i = 0; i < only.size(); ++i) o << (i ? ", " : "") << only[i];
    o << "}], [1 | t in 1.." << only.size() << "], " << agents << ");  % " << model::to_string(kind) << "s\n";
  }
  const std::size_t k = p.composites.size();
  o << "\n% spans of composite nodes\nint: k = " << k << ";\narray[1..k] of var 0..horizon: S;\n"
    << "array[1..k] of var 0..horizon: E;\n";
  auto start = [](const Problem::Child& c) { return (c.leaf ? "s[" : "S[") + std::to_string(c.index + 1) + "]"; };
  auto end = [](const Problem::Child& c) { return (c.leaf ? "e[" : "E[") + std::to_string(c.index + 1) + "]"; };
  for (std::size_t c = 0; c < k; ++c) {
    const auto& node = cell.node(p.composites[c]);
    const auto& ch = p.children[c];
    o << "% " << c + 1 << ": " << model::to_string(node.kind) << " " << cell.path(p.composites[c]) << "\n";
    o << "constraint S[" << c + 1 << "] = min([";
    for (std::size_t i = 0; i < ch.size(); ++i) o << (i ? ", " : "") << start(ch[i]);
    o << "]);\nconstraint E[" << c + 1 << "] = max([";
    for (std::size_t i = 0; i < ch.size(); ++i) o << (i ? ", " : "") << end(ch[i]);
    o << "]);\n";
    if (node.kind == NodeKind::sequential)
      for (std::size_t i = 0; i + 1 < ch.size(); ++i) o << "constraint " << end(ch[i]) << " <= " << start(ch[i + 1]) << ";\n";
  }
  o << "\n% independent nodes: tasks under different children never overlap (zero-length tasks excepted).\n"
    << "% Children that are tasks share one unit resource; other pairs are disjunctions; and, redundant, the\n"
    << "% children's longest tasks add up within the node's span (the children are busy at disjoint times).\n";
  for (std::size_t c = 0; c < k; ++c) {
    if (cell.node(p.composites[c]).kind != NodeKind::independent) continue;
    std::vector<int> leaves;
    for (const auto& child : p.children[c])
      if (child.leaf) leaves.push_back(child.index + 1);
    if (leaves.size() >= 2) {
      o << "constraint cumulative([";
      for (std::size_t i = 0; i < leaves.size(); ++i) o << (i ? ", " : "") << "s[" << leaves[i] << "]";
      o << "], [";
      for (std::size_t i = 0; i < leaves.size(); ++i) o << (i ? ", " : "") << "d[" << leaves[i] << "]";
      o << "], [1 | i in 1.." << leaves.size() << "], 1);\n";
    }
    o << "constraint E[" << c + 1 << "] - S[" << c + 1 << "] >= 0";
    for (const auto& child : p.children[c]) {
      o << " + max([";
      for (std::size_t i = 0; i < child.leaves.size(); ++i) o << (i ? ", " : "") << "d[" << child.leaves[i] + 1 << "]";
      o << "])";
    }
    o << ";\n";
  }
  for_each_independent_pair(cell, p, false, [&](int i, int j) {
    o << "constraint e[" << i + 1 << "] <= s[" << j + 1 << "] \\/ e[" << j + 1 << "] <= s[" << i + 1 << "] \\/ d["
      << i + 1 << "] = 0 \\/ d[" << j + 1 << "] = 0;\n";
  });
  if (!cell.precedences.empty()) o << "\n% extra precedences: before ends before after starts\n";
  for (const auto& pr : cell.precedences) {
    int b = p.task_of[pr.before.index()], a = p.task_of[pr.after.index()];
    if (b >= 0 && a >= 0) o << "constraint e[" << b + 1 << "] <= s[" << a + 1 << "];\n";
  }
  o << "\nvar 0..horizon: makespan = max(e);\n"
    << "% Search: each task in turn (HTN order), a random capable agent, then its earliest start, with Luby\n"
    << "% restarts; the search stays complete, so a solver can prove an optimum.\n"
    << "solve :: seq_search([seq_search([int_search([agent[t]], input_order, indomain_random),\n"
    << "                                 int_search([s[t]], input_order, indomain_min)]) | t in 1..n])\n"
    << "  :: restart_luby(100)\n"
    << "  minimize makespan;\n"
    << "output [\"makespan = \", show(makespan), \"\\n\"] ++\n"
    << "  [\"task \" ++ task_name[t] ++ \" agent \" ++ agent_name[fix(agent[t])] ++ \" start \" ++ show(s[t]) ++\n"
    << "   \" end \" ++ show(e[t]) ++ \"\\n\" | t in 1..n];\n";
  return o.str();
}

std::string lp(const model::Cell& cell, const Problem& p) {
  const std::size_t n = p.tasks.size(), m = cell.agents.size();
  const std::string M = model::exact_number(std::max(1.0, p.horizon));
  std::ostringstream o;
  o << "\\ mend export-model: cell '" << cell.name << "', " << n << " atomic tasks, " << m << " agents (CPLEX LP)\n"
    << "\\ s<t>, e<t>: start and end of task t (seconds); x<t>_<a> = 1: agent a does task t; C: makespan;\n"
    << "\\ S<c>, E<c>: span of composite c; y<i>_<j> = 1: task i before task j; big M = " << M << "\n";
  for (std::size_t t = 0; t < n; ++t) o << "\\ task " << t + 1 << " = " << cell.path(p.tasks[t]) << "\n";
  for (std::size_t a = 0; a < m; ++a) o << "\\ agent " << a + 1 << " = " << cell.agents[a].name << "\n";
  for (std::size_t c = 0; c < p.composites.size(); ++c)
    o << "\\ composite " << c + 1 << " = " << model::to_string(cell.node(p.composites[c]).kind) << " "
      << cell.path(p.composites[c]) << "\n";
  auto x = [](std::size_t t, std::size_t a) { return "x" + std::to_string(t + 1) + "_" + std::to_string(a + 1); };
  auto y = [](int i, int j) { return "y" + std::to_string(i + 1) + "_" + std::to_string(j + 1); };
  auto sv = [](std::size_t t) { return "s" + std::to_string(t + 1); };
  auto ev = [](std::size_t t) { return "e" + std::to_string(t + 1); };
  o << "Minimize\n obj: C\nSubject To\n";
  for (std::size_t t = 0; t < n; ++t) {
    o << " assign" << t + 1 << ":";
    for (std::size_t a = 0; a < m; ++a)
      if (p.duration[t][a] >= 0) o << " + " << x(t, a);
    o << " = 1\n end" << t + 1 << ": " << ev(t) << " - " << sv(t);
    for (std::size_t a = 0; a < m; ++a)
      if (p.duration[t][a] > 0) o << " - " << model::exact_number(p.duration[t][a]) << " " << x(t, a);
    o << " = 0\n makespan" << t + 1 << ": C - " << ev(t) << " >= 0\n";
  }
  auto start = [&](const Problem::Child& c) { return c.leaf ? sv(c.index) : "S" + std::to_string(c.index + 1); };
  auto end = [&](const Problem::Child& c) { return c.leaf ? ev(c.index) : "E" + std::to_string(c.index + 1); };
  int row = 0;
  for (std::size_t c = 0; c < p.composites.size(); ++c) {
    const auto& ch = p.children[c];
    for (const auto& child : ch) {
      o << " span" << ++row << ": S" << c + 1 << " - " << start(child) << " <= 0\n";
      o << " span" << ++row << ": E" << c + 1 << " - " << end(child) << " >= 0\n";
    }
    if (cell.node(p.composites[c]).kind == NodeKind::sequential)
      for (std::size_t i = 0; i + 1 < ch.size(); ++i)
        o << " seq" << ++row << ": " << end(ch[i]) << " - " << start(ch[i + 1]) << " <= 0\n";
  }
  for (const auto& pr : cell.precedences) {
    int b = p.task_of[pr.before.index()], a = p.task_of[pr.after.index()];
    if (b >= 0 && a >= 0) o << " prec" << ++row << ": " << ev(static_cast<std::size_t>(b)) << " - "
                            << sv(static_cast<std::size_t>(a)) << " <= 0\n";
  }
  // Ordered pairs: one y per pair, shared by the agent and the independence disjunctions.
  std::vector<std::pair<int, int>> pairs;
  for_each_independent_pair(cell, p, true, [&](int i, int j) {
    pairs.emplace_back(i, j);
    o << " ind" << ++row << ": " << ev(static_cast<std::size_t>(i)) << " - " << sv(static_cast<std::size_t>(j))
      << " + " << M << " " << y(i, j) << " <= " << M << "\n";
    o << " ind" << ++row << ": " << ev(static_cast<std::size_t>(j)) << " - " << sv(static_cast<std::size_t>(i))
      << " - " << M << " " << y(i, j) << " <= 0\n";
  });
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      for (std::size_t a = 0; a < m; ++a) {
        if (p.duration[i][a] < 0 || p.duration[j][a] < 0) continue;
        pairs.emplace_back(static_cast<int>(i), static_cast<int>(j));
        const auto yi = y(static_cast<int>(i), static_cast<int>(j));
        o << " agent" << ++row << ": " << ev(i) << " - " << sv(j) << " + " << M << " " << yi << " + " << M << " "
          << x(i, a) << " + " << M << " " << x(j, a) << " <= " << model::exact_number(3 * std::max(1.0, p.horizon))
          << "\n";
        o << " agent" << ++row << ": " << ev(j) << " - " << sv(i) << " - " << M << " " << yi << " + " << M << " "
          << x(i, a) << " + " << M << " " << x(j, a) << " <= " << model::exact_number(2 * std::max(1.0, p.horizon))
          << "\n";
      }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  o << "Bounds\n";
  for (std::size_t t = 0; t < n; ++t) o << " 0 <= " << sv(t) << " <= " << M << "\n";
  o << "Binary\n";
  for (std::size_t t = 0; t < n; ++t)
    for (std::size_t a = 0; a < m; ++a)
      if (p.duration[t][a] >= 0) o << " " << x(t, a) << "\n";
  for (const auto& [i, j] : pairs) o << " " << y(i, j) << "\n";
  o << "End\n";
  return o.str();
}

}  // namespace

std::expected<ExportedModel, model::Error> export_model(const model::Cell& cell, ModelFormat format) {
  auto p = build(cell);
  if (!p) return std::unexpected(p.error());
  if (format == ModelFormat::lp) return ExportedModel{lp(cell, *p), 1};
  auto unit = time_unit(*p);
  if (!unit) {
    model::Error e;
    e.message = "durations need a finer time unit than 1 ms; MiniZinc times are integers";
    e.details.error("time-unit", e.message, {}, {}, "round the task model's durations to milliseconds");
    return std::unexpected(std::move(e));
  }
  return ExportedModel{minizinc(cell, *p, *unit), *unit};
}

}  // namespace mend::exporter
