#include <mend/io/contingency_io.hpp>
#include <mend/io/suite_io.hpp>
#include <mend/model/number.hpp>

#include <algorithm>
#include <set>

namespace mend::io {
namespace {

constexpr std::string_view top_keys[] = {"suite", "split", "cell", "seeds", "case_study", "scenarios"};
constexpr std::string_view scenario_keys[] = {"name", "category", "at", "failed", "agent", "part", "description",
                                              "instruction", "seed", "expect"};
constexpr std::string_view contingency_keys[] = {"name", "category", "failed", "agent", "part", "description"};
constexpr std::string_view expect_keys[] = {"steps", "unavailable", "idle_agent", "nothing_blocked", "agents",
                                            "agents_not", "disassembly", "redo"};
constexpr std::string_view case_keys[] = {"scenario", "reference"};
constexpr std::string_view reference_keys[] = {"what", "nodes", "makespan", "increase_percent", "source"};

std::string listed(std::span<const std::string_view> keys) {
  std::string out;
  for (auto k : keys) out += (out.empty() ? "" : ", ") + std::string(k);
  return out;
}

class Reader {
 public:
  Reader(std::filesystem::path folder, model::Diagnostics& problems) : folder_(std::move(folder)), problems_(problems) {}

  void known(const Value& map, std::span<const std::string_view> keys, const std::string& what) {
    for (std::size_t i = 0; i < map.keys.size(); ++i)
      if (std::find(keys.begin(), keys.end(), map.keys[i].name) == keys.end())
        problems_.error("unknown-key", "unknown key '" + map.keys[i].name + "' in " + what, map.keys[i].mark, {},
                        "use " + listed(keys));
  }

  bool is_map(const Value& v, const std::string& what, const std::string& fix) {
    if (v.is_map()) return true;
    problems_.error("wrong-type", what + " must be a map, found " + std::string(v.kind_name()), v.mark, {}, fix);
    return false;
  }

  std::string text(const Value& map, std::string_view key, bool required, const std::string& fix) {
    const Value* v = map.find(key);
    if (!v) {
      if (required) problems_.error("missing-" + std::string(key), "'" + std::string(key) + "' is missing", map.mark, {}, fix);
      return {};
    }
    if (!v->is_scalar() || v->text.empty()) {
      problems_.error("wrong-type", "'" + std::string(key) + "' must be non-empty text", v->mark, {}, fix);
      return {};
    }
    return v->text;
  }

  std::optional<double> number(const Value& map, std::string_view key, const std::string& fix) {
    const Value* v = map.find(key);
    const auto n = v ? v->number() : std::nullopt;
    if (!n || model::time_range_problem(*n) || *n < 0) {
      problems_.error(v ? "wrong-type" : "missing-" + std::string(key),
                      "'" + std::string(key) + "' must be a number of at least 0 within the model's range",
                      v ? v->mark : map.mark, {}, fix);
      return std::nullopt;
    }
    return n;
  }

  std::optional<bool> flag(const Value& map, std::string_view key) {
    const Value* v = map.find(key);
    if (!v) return std::nullopt;
    auto b = v->boolean();
    if (!b) problems_.error("wrong-type", "'" + std::string(key) + "' must be true or false", v->mark, {}, "write true or false");
    return b;
  }

  std::vector<std::string> agents(const Value& map, std::string_view key, const model::Cell& cell) {
    std::vector<std::string> out;
    const Value* v = map.find(key);
    if (!v) return out;
    if (!v->is_sequence()) {
      problems_.error("wrong-type", "'" + std::string(key) + "' must be a list of agent ids", v->mark, {},
                      "write [arm_A1, tech_A]");
      return out;
    }
    for (const Value& item : v->items) {
      if (!item.is_scalar() || !cell.find_agent(item.text))
        problems_.error("unknown-agent", "'" + item.text + "' is not an agent of the cell", item.mark, {},
                        "use an agent id of " + cell.name);
      else
        out.push_back(item.text);
    }
    return out;
  }

  model::Expectation expectation(const Value& v, const model::Cell& cell) {
    model::Expectation e;
    if (!is_map(v, "'expect'", "write expect: {steps: [reattempt], redo: true}")) return e;
    known(v, expect_keys, "'expect'");
    if (const Value* steps = v.find("steps")) {
      if (!steps->is_sequence())
        problems_.error("wrong-type", "'steps' must be a list of step kinds", steps->mark, {},
                        "write steps: [retreat, reattempt]");
      else
        for (const Value& s : steps->items) {
          if (auto kind = s.is_scalar() ? model::parse_step_kind(s.text) : std::nullopt)
            e.steps.push_back(*kind);
          else
            problems_.error("unknown-step", "'" + s.text + "' is not a kind of step", s.mark, {},
                            "use one of " + model::step_kind_names());
        }
    }
    e.unavailable = flag(v, "unavailable").value_or(false);
    e.idle_agent = flag(v, "idle_agent").value_or(false);
    e.nothing_blocked = flag(v, "nothing_blocked").value_or(false);
    e.agents = agents(v, "agents", cell);
    e.agents_not = agents(v, "agents_not", cell);
    e.disassembly = flag(v, "disassembly");
    e.redo = flag(v, "redo");
    return e;
  }

  void scenario(const Value& v, const model::Cell& cell, model::Suite& out) {
    if (!is_map(v, "a scenario", "write {name: ..., category: ..., at: SECONDS, ...}")) return;
    known(v, scenario_keys, "a scenario");
    model::SuiteScenario s;
    s.mark = v.mark;
    s.name = text(v, "name", true, "name the scenario");
    if (auto at = number(v, "at", "write at: SECONDS (the detection time on the cell clock)")) s.at = *at;
    Value contingency = model::map_value(v.mark);
    for (std::size_t i = 0; i < v.keys.size(); ++i)
      if (std::ranges::find(contingency_keys, v.keys[i].name) != std::end(contingency_keys))
        model::put(contingency, v.keys[i].name, v.items[i], v.keys[i].mark);
    std::vector<ContingencyEntry> entries;
    read_contingency_entry(contingency, cell, false, entries, problems_);
    if (!entries.empty()) s.contingency = std::move(entries.front().contingency);
    if (!s.contingency.category)
      problems_.error("missing-category", "scenario '" + s.name + "' needs its category", v.mark, {},
                      "add category: agent, task, motion, part or misc");
    if (s.contingency.failed.empty() && s.contingency.agent.empty())
      problems_.error("missing-failed", "scenario '" + s.name + "' names neither a failed node nor an agent", v.mark, {},
                      "add failed: TASK, or agent: AGENT (then the task it is doing fails)");
    s.instruction = text(v, "instruction", false, "write the expert's instruction as one line of text");
    if (const Value* seed = v.find("seed")) s.seed = seed_file(*seed);
    if (const Value* e = v.find("expect")) s.expect = expectation(*e, cell);
    else problems_.error("missing-expect", "scenario '" + s.name + "' states no properties", v.mark, {},
                         "add expect: {steps: [...], ...}: what an acceptable procedure must have");
    if (!s.name.empty() && !names_.insert(s.name).second)
      problems_.error("duplicate-name", "two scenarios are named '" + s.name + "'", v.mark, {}, "give each its own name");
    out.scenarios.push_back(std::move(s));
  }

  // A procedure file named relative to the suite, which must be there.
  std::filesystem::path seed_file(const Value& v) {
    if (!v.is_scalar() || v.text.empty()) {
      problems_.error("wrong-type", "a seed must be the path of a procedure file", v.mark, {},
                      "give the path of the approved procedure, relative to the suite file");
      return {};
    }
    auto path = folder_ / v.text;
    if (!std::filesystem::is_regular_file(path))
      problems_.error("missing-file", "seed procedure " + path.string() + " is not there", v.mark, {},
                      "give the path of a procedure file, relative to the suite file");
    return path;
  }

  // Approved procedures stored before the run that belong to no scenario (a held-back suite's examples).
  void seeds(const Value& v, model::Suite& out) {
    if (!v.is_sequence()) {
      problems_.error("wrong-type", "'seeds' must be a list of procedure files", v.mark, {},
                      "write seeds: [../repository/x.py, ...]");
      return;
    }
    for (const Value& item : v.items) out.seeds.push_back(seed_file(item));
  }

  void case_study(const Value& v, model::Suite& out) {
    if (!is_map(v, "'case_study'", "write case_study: {scenario: NAME, reference: [...]}")) return;
    known(v, case_keys, "'case_study'");
    out.case_study = text(v, "scenario", true, "name the scenario of the case study");
    if (!out.case_study.empty() && !names_.contains(out.case_study))
      problems_.error("unknown-scenario", "the case study '" + out.case_study + "' is not a scenario of the suite",
                      v.find("scenario")->mark, {}, "use the name of one of the scenarios");
    if (const Value* refs = v.find("reference")) {
      if (!refs->is_sequence()) {
        problems_.error("wrong-type", "'reference' must be a list", refs->mark, {}, "write reference: [{what: ...}]");
        return;
      }
      for (const Value& r : refs->items) {
        if (!is_map(r, "a reference", "write {what, nodes, makespan, increase_percent, source}")) continue;
        known(r, reference_keys, "a reference");
        model::Reference ref;
        ref.what = text(r, "what", true, "say what the figure is");
        ref.source = text(r, "source", true, "say where the figure comes from");
        ref.nodes = number(r, "nodes", "write the procedure's node count").value_or(0);
        ref.makespan = number(r, "makespan", "write the makespan in seconds").value_or(0);
        ref.increase_percent = number(r, "increase_percent", "write the increase over the nominal makespan").value_or(0);
        out.references.push_back(std::move(ref));
      }
    }
  }

 private:
  std::filesystem::path folder_;
  model::Diagnostics& problems_;
  std::set<std::string> names_;
};

}  // namespace

std::expected<model::Suite, model::Error> read_suite(const std::filesystem::path& path, const SuiteCellLoader& load_cell) {
  auto doc = read_document(path);
  if (!doc) return std::unexpected(doc.error());
  model::Diagnostics problems;
  const std::string file = path.string();
  auto fail = [&](model::ErrorKind kind) {
    return std::unexpected(model::Error{file + ": the suite has problems", problems, kind});
  };
  Reader reader(path.parent_path(), problems);
  if (!reader.is_map(*doc, "a suite", "write suite:, cell:, case_study: and scenarios: [...]")) return fail(model::ErrorKind::unreadable);
  reader.known(*doc, top_keys, "a suite");
  model::Suite out;
  out.name = reader.text(*doc, "suite", false, "name the suite");
  if (out.name.empty()) out.name = path.stem().string();
  out.split = reader.text(*doc, "split", false, "name the split, e.g. split: dev");
  if (out.split.empty()) out.split = path.stem().string();
  const std::string cell = reader.text(*doc, "cell", true, "give the cell file, relative to the suite file");
  if (cell.empty()) return fail(model::ErrorKind::invalid);
  out.cell = path.parent_path() / cell;
  auto loaded = load_cell(out.cell);
  if (!loaded) return std::unexpected(loaded.error());
  if (const Value* seeds = doc->find("seeds")) reader.seeds(*seeds, out);
  const Value* scenarios = doc->find("scenarios");
  if (!scenarios || !scenarios->is_sequence() || scenarios->items.empty())
    problems.error(scenarios ? "wrong-type" : "missing-scenarios", "a suite needs a non-empty list of scenarios",
                   scenarios ? scenarios->mark : doc->mark, {}, "add scenarios: [{name: ..., ...}]");
  else
    for (const Value& item : scenarios->items) reader.scenario(item, **loaded, out);
  if (const Value* c = doc->find("case_study")) reader.case_study(*c, out);
  if (problems.has_errors()) {
    const bool shape = std::ranges::any_of(problems.items, [](const model::Diagnostic& d) { return d.code == "wrong-type"; });
    return fail(shape ? model::ErrorKind::unreadable : model::ErrorKind::invalid);
  }
  return out;
}

}  // namespace mend::io
