#include <mend/io/contingency_io.hpp>
#include <mend/io/suite_io.hpp>
#include <mend/model/number.hpp>

#include <algorithm>
#include <set>

namespace mend::io {
namespace {

constexpr std::string_view top_keys[] = {"suite", "split", "cell", "seeds", "requirements", "negatives",
                                         "positives", "case_study", "scenarios"};
constexpr std::string_view scenario_keys[] = {"name", "category", "at", "failed", "agent", "part", "description",
                                              "instruction", "seed", "expect"};
constexpr std::string_view contingency_keys[] = {"name", "category", "failed", "agent", "part", "description"};
constexpr std::string_view expect_keys[] = {"steps", "unavailable", "idle_agent", "nothing_blocked", "agents",
                                            "agents_not"};
constexpr std::string_view requirements_top_keys[] = {"requirements_for", "scenarios"};
constexpr std::string_view requirements_keys[] = {"name", "why", "required", "allowed_agents", "forbidden_agents"};
constexpr std::string_view required_keys[] = {"action", "object", "agent", "duration_s", "until_s"};
constexpr std::string_view manifest_top_keys[] = {"entries"};
constexpr std::string_view manifest_keys[] = {"file", "suite", "scenario", "category", "failed", "at",
                                              "makespan_in_situ", "kind", "wrong", "why"};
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
    const Value* v = map.find(key);
    return v ? agent_ids(*v, key, cell, false) : std::vector<std::string>{};
  }

  // A list of agent ids (or one id, when `one_ok`), each an agent of the cell.
  std::vector<std::string> agent_ids(const Value& v, std::string_view key, const model::Cell& cell, bool one_ok) {
    std::vector<std::string> out;
    if (!v.is_sequence() && !(one_ok && v.is_scalar())) {
      problems_.error("wrong-type", "'" + std::string(key) + "' must be a list of agent ids", v.mark, {},
                      "write [arm_A1, tech_A]");
      return out;
    }
    const std::span<const Value> items = v.is_sequence() ? std::span<const Value>(v.items) : std::span<const Value>(&v, 1);
    for (const Value& item : items) {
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
    if (!is_map(v, "'expect'", "write expect: {steps: [reattempt], agents: [tech_C]}")) return e;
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
    return e;
  }

  // [lo, hi] in seconds, 0 <= lo <= hi.
  std::optional<model::SecondsRange> range(const Value& v, std::string_view key) {
    const auto lo = v.is_sequence() && v.items.size() == 2 ? v.items[0].number() : std::nullopt;
    const auto hi = v.is_sequence() && v.items.size() == 2 ? v.items[1].number() : std::nullopt;
    if (!lo || !hi || *lo < 0 || *hi < *lo || model::time_range_problem(*hi)) {
      problems_.error("wrong-type", "'" + std::string(key) + "' must be [LO, HI] seconds with 0 <= LO <= HI", v.mark,
                      {}, "write " + std::string(key) + ": [8, 25]");
      return std::nullopt;
    }
    return model::SecondsRange{*lo, *hi};
  }

  void required_action(const Value& v, const model::Cell& cell, model::Requirements& out) {
    if (!is_map(v, "a required action", "write {action: fasten, object: wheel_fl, agent: arm_J1, duration_s: [8, 14]}"))
      return;
    known(v, required_keys, "a required action");
    model::RequiredAction a;
    a.mark = v.mark;
    const std::string action = text(v, "action", true, "name the action: " + model::step_kind_names());
    const auto kind = model::parse_step_kind(action);
    if (!action.empty() && (!kind || *kind == model::StepKind::human))
      problems_.error("unknown-action", "'" + action + "' is not an action", v.find("action")->mark, {},
                      "use one of " + model::step_kind_names() + " (not human)");
    if (kind) a.action = *kind;
    a.object = text(v, "object", true, "name the part, task or (for set_unavailable) agent acted on");
    const bool agent_object = a.action == model::StepKind::set_unavailable;
    if (!a.object.empty() &&
        (agent_object ? !cell.find_agent(a.object) : !cell.find_part(a.object) && !cell.find_node(a.object)))
      problems_.error("unknown-object", "'" + a.object + "' is not " + (agent_object ? "an agent" : "a part or task") +
                                            " of the cell",
                      v.find("object")->mark, {}, agent_object ? "use an agent id" : "use a part id or a task id");
    if (const Value* agent = v.find("agent")) a.agents = agent_ids(*agent, "agent", cell, true);
    if (const Value* d = v.find("duration_s")) a.duration = range(*d, "duration_s");
    if (const Value* u = v.find("until_s")) {
      if (!agent_object)
        problems_.error("wrong-key", "'until_s' is only for set_unavailable", u->mark, {}, "remove until_s");
      if (u->is_scalar() && u->text == "none")
        a.no_return = true;
      else
        a.until = range(*u, "until_s");
    }
    out.required.push_back(std::move(a));
  }

  // The suite's requirements file: one entry per scenario, by name.
  void requirements(const Value& v, const model::Cell& cell, model::Suite& out) {
    const auto path = file_named(v, "a requirements file");
    if (path.empty()) return;
    auto doc = read_document(path);
    if (!doc) {
      problems_.error("unreadable", doc.error().str(), v.mark, {}, "fix the requirements file");
      return;
    }
    if (!is_map(*doc, "a requirements file", "write requirements_for: SUITE and scenarios: [...]")) return;
    known(*doc, requirements_top_keys, "a requirements file");
    const Value* list = doc->find("scenarios");
    if (!list || !list->is_sequence()) {
      problems_.error("missing-scenarios", "a requirements file needs a list of scenarios", doc->mark, {},
                      "add scenarios: [{name: ..., required: [...]}]");
      return;
    }
    for (const Value& item : list->items) {
      if (!is_map(item, "a scenario's requirements", "write {name: ..., required: [...], allowed_agents: [...]}"))
        continue;
      known(item, requirements_keys, "a scenario's requirements");
      const std::string name = text(item, "name", true, "name the scenario");
      auto scenario = std::ranges::find(out.scenarios, name, &model::SuiteScenario::name);
      if (scenario == out.scenarios.end()) {
        if (!name.empty())
          problems_.error("unknown-scenario", "'" + name + "' is not a scenario of the suite", item.mark, {},
                          "use the name of one of the suite's scenarios");
        continue;
      }
      if (scenario->requirements) {
        problems_.error("duplicate-name", "requirements for '" + name + "' are given twice", item.mark, {},
                        "give each scenario's requirements once");
        continue;
      }
      model::Requirements r;
      r.mark = item.mark;
      r.why = text(item, "why", false, "say in one line why these actions are right");
      if (const Value* req = item.find("required")) {
        if (!req->is_sequence())
          problems_.error("wrong-type", "'required' must be a list of actions", req->mark, {},
                          "write required: [{action: ..., object: ...}]");
        else
          for (const Value& a : req->items) required_action(a, cell, r);
      }
      if (item.find("allowed_agents")) r.allowed_agents = agents(item, "allowed_agents", cell);
      r.forbidden_agents = agents(item, "forbidden_agents", cell);
      scenario->requirements = std::move(r);
    }
    for (const auto& s : out.scenarios)
      if (!s.requirements)
        problems_.error("missing-requirements", "scenario '" + s.name + "' has no requirements in " + path.string(),
                        v.mark, {}, "add {name: " + s.name + ", required: [...]} to the requirements file");
  }

  // A manifest of judge check procedures; only the entries for this suite (`suite` its file name) are kept.
  void judge_set(const Value& v, bool correct, const model::Cell& cell, const std::string& suite_file,
                 model::Suite& out) {
    const auto path = file_named(v, "a manifest");
    if (path.empty()) return;
    auto doc = read_document(path);
    if (!doc) {
      problems_.error("unreadable", doc.error().str(), v.mark, {}, "fix the manifest");
      return;
    }
    if (!is_map(*doc, "a manifest", "write entries: [{file: ..., suite: ..., scenario: ...}]")) return;
    known(*doc, manifest_top_keys, "a manifest");
    const Value* entries = doc->find("entries");
    if (!entries || !entries->is_sequence()) {
      problems_.error("missing-entries", "a manifest needs a list of entries", doc->mark, {}, "add entries: [...]");
      return;
    }
    Reader inner(path.parent_path(), problems_);
    for (const Value& e : entries->items) {
      if (!is_map(e, "a manifest entry", "write {file: ..., suite: ..., scenario: ..., failed: ..., at: ...}")) continue;
      known(e, manifest_keys, "a manifest entry");
      if (text(e, "suite", true, "name the suite file the entry is for") != suite_file) continue;
      model::JudgeCase c;
      c.mark = e.mark;
      c.correct = correct;
      c.scenario = text(e, "scenario", true, "name the scenario");
      if (!c.scenario.empty() && std::ranges::find(out.scenarios, c.scenario, &model::SuiteScenario::name) ==
                                     out.scenarios.end())
        problems_.error("unknown-scenario", "'" + c.scenario + "' is not a scenario of " + suite_file,
                        e.find("scenario")->mark, {}, "use the name of one of its scenarios");
      c.failed = text(e, "failed", true, "name the task that fails at `at`");
      if (!c.failed.empty() && !cell.find_node(c.failed))
        problems_.error("unknown-node", "'" + c.failed + "' is not a node of the cell", e.find("failed")->mark, {},
                        "use a task id of " + cell.name);
      if (auto at = number(e, "at", "write at: SECONDS (the detection time)")) c.at = *at;
      if (const Value* f = e.find("file")) c.file = inner.file_named(*f, "a procedure file");
      else problems_.error("missing-file", "the entry names no procedure file", e.mark, {}, "add file: NAME.py");
      c.kind = text(e, "kind", false, "name the kind of error");
      c.wrong = text(e, "wrong", false, "say what is wrong");
      out.judge_cases.push_back(std::move(c));
    }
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

  // A file named relative to this reader's folder, which must be there; empty when it is not.
  std::filesystem::path file_named(const Value& v, const std::string& what) {
    if (!v.is_scalar() || v.text.empty()) {
      problems_.error("wrong-type", what + " must be given as a path", v.mark, {},
                      "give the path of " + what + ", relative to the file that names it");
      return {};
    }
    auto path = folder_ / v.text;
    if (!std::filesystem::is_regular_file(path)) {
      problems_.error("missing-file", what + " " + path.string() + " is not there", v.mark, {},
                      "give the path of " + what + ", relative to the file that names it");
      return {};
    }
    return path;
  }

  std::filesystem::path seed_file(const Value& v) { return file_named(v, "seed procedure"); }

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
  if (const Value* r = doc->find("requirements")) reader.requirements(*r, **loaded, out);
  const std::string suite_file = path.filename().string();
  if (const Value* n = doc->find("negatives")) reader.judge_set(*n, false, **loaded, suite_file, out);
  if (const Value* p = doc->find("positives")) reader.judge_set(*p, true, **loaded, suite_file, out);
  if (problems.has_errors()) {
    const bool shape = std::ranges::any_of(problems.items, [](const model::Diagnostic& d) { return d.code == "wrong-type"; });
    return fail(shape ? model::ErrorKind::unreadable : model::ErrorKind::invalid);
  }
  return out;
}

}  // namespace mend::io
