#include <mend/report/json.hpp>

#include <mend/procedure/syntax.hpp>
#include <mend/report/text.hpp>

namespace mend::report {
namespace {

std::string agent_name(const model::Cell& cell, model::AgentId agent) {
  return agent.valid() && agent.index() < cell.agents.size() ? cell.agent(agent).name : std::string("?");
}

Json duration(const model::Duration& d) {
  Json j{{"kind", std::string(model::to_string(d.kind))}, {"mean", d.mean()}};
  if (d.kind == model::Duration::Kind::deterministic) {
    j["seconds"] = d.a;
  } else if (d.kind == model::Duration::Kind::uniform) {
    j["low"] = d.a;
    j["high"] = d.b;
  } else {
    j["stddev"] = d.b;
  }
  return j;
}

Json capable(const model::Cell& cell, const model::Node& n) {
  Json out = Json::array();
  for (const model::Capability& c : n.capabilities) {
    Json cj{{"agent", agent_name(cell, c.agent)}};
    if (c.duration) cj["duration"] = duration(*c.duration);
    out.push_back(std::move(cj));
  }
  return out;
}

NodeRole role_of(const std::string& path, bool failed, const NodeRoles& roles) {
  const auto given = roles.find(path);
  if (given != roles.end()) return given->second;
  return failed ? NodeRole::failed : NodeRole::original;
}

// One node without its children: {id, path, kind, role?, line?, capable, parts?, status?, status_text?}.
Json node(const model::Cell& cell, model::NodeId id, const CellView& view) {
  const model::Node& n = cell.node(id);
  const std::string path = cell.path(id);
  const bool failed = view.state && view.state->status(id) == model::TaskStatus::failed;
  Json j{{"id", n.name}, {"path", path}, {"kind", std::string(model::to_string(n.kind))}};
  if (view.roles) j["role"] = std::string(to_string(role_of(path, failed, *view.roles)));
  if (n.mark.line > 0) j["line"] = n.mark.line;
  if (n.kind != model::NodeKind::atomic) return j;
  j["capable"] = capable(cell, n);
  Json parts = Json::array();
  for (model::PartId p : n.parts)
    if (p.valid() && p.index() < cell.parts.size()) parts.push_back(cell.part(p).name);
  if (!parts.empty()) j["parts"] = std::move(parts);
  if (view.state) {
    j["status"] = std::string(model::to_string(view.state->status(id)));
    j["status_text"] = task_status_text(cell, *view.state, id);
  }
  return j;
}

// The HTN as nested nodes, built from the leaves up (in reverse pre-order every child precedes its parent),
// so that no depth needs a call stack.
Json tree(const model::Cell& cell, const CellView& view) {
  if (!cell.root.valid()) return nullptr;
  const auto order = cell.preorder();
  const auto depth = node_depths(cell, order);
  std::vector<Json> built(cell.nodes.size());
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    const model::NodeId id = *it;
    if (view.max_depth >= 0 && depth[id.index()] > view.max_depth) continue;
    Json j = node(cell, id, view);
    const model::Node& n = cell.node(id);
    if (n.kind != model::NodeKind::atomic) {
      Json children = Json::array();
      if (view.max_depth >= 0 && depth[id.index()] == view.max_depth && !n.children.empty()) j["truncated"] = true;
      else
        for (model::NodeId c : n.children) children.push_back(std::move(built[c.index()]));
      j["children"] = std::move(children);
    }
    built[id.index()] = std::move(j);
  }
  return std::move(built[cell.root.index()]);
}

Json agents(const model::Cell& cell) {
  Json out = Json::array();
  for (const model::Agent& a : cell.agents) {
    Json j{{"id", a.name},
           {"kind", std::string(model::to_string(a.kind))},
           {"state", std::string(model::to_string(a.state))}};
    if (a.station) j["station"] = *a.station;
    out.push_back(std::move(j));
  }
  return out;
}

Json state_of(const model::Cell& cell, const model::ExecutionState& state) {
  Json away = Json::array();
  for (const model::Unavailability& u : state.unavailable) {
    Json j{{"agent", agent_name(cell, u.agent)}, {"from", u.from}};
    if (u.until) j["until"] = *u.until;
    away.push_back(std::move(j));
  }
  return {{"now", state.now}, {"tasks", task_counts_text(cell, state)}, {"unavailable", away}};
}

}  // namespace

std::string dump(const Json& value) { return value.dump(2, ' ', false, Json::error_handler_t::replace); }

Json diagnostic(const model::Diagnostic& d) {
  Json j{{"severity", d.severity == model::Severity::error ? "error" : "warning"},
         {"code", d.code},
         {"message", d.message}};
  if (!d.mark.file.empty()) j["file"] = d.mark.file.str();
  if (d.mark.line > 0) j["line"] = d.mark.line;
  if (d.mark.column > 0) j["column"] = d.mark.column;
  if (!d.node_path.empty()) j["node_path"] = d.node_path;
  if (!d.hint.empty()) j["hint"] = d.hint;
  if (d.count > 1) j["count"] = d.count;
  return j;
}

Json diagnostics(const model::Diagnostics& found) {
  Json list = Json::array();
  for (const auto& d : found.summarised().items) list.push_back(diagnostic(d));
  return list;
}

std::string_view error_kind(model::ErrorKind kind) {
  switch (kind) {
    case model::ErrorKind::invalid: return "invalid";
    case model::ErrorKind::unreadable: return "unreadable";
    case model::ErrorKind::unwritable: return "unwritable";
  }
  return "invalid";
}

Json failure(const Failure& f) {
  Json error{{"kind", f.kind}, {"message", f.message}};
  if (!f.where.empty()) error["where"] = f.where;
  if (!f.fix.empty()) error["fix"] = f.fix;
  return {{"ok", false}, {"error", std::move(error)}, {"diagnostics", diagnostics(f.details)}};
}

Json failure(const std::string& where, const model::Error& error, const std::string& fix) {
  return failure({std::string(error_kind(error.kind)), error.message, where, fix, error.details});
}

Json validation(const std::string& cell, const model::Diagnostics& found) {
  return {{"cell", cell},
          {"ok", !found.has_errors()},
          {"errors", found.error_count()},
          {"warnings", found.warning_count()},
          {"diagnostics", diagnostics(found)}};
}

Json summary(const model::Summary& s) {
  Json j{{"nodes", s.nodes},
         {"atomic", s.atomic},
         {"internal", s.internal()},
         {"sequential", s.sequential},
         {"parallel", s.parallel},
         {"independent", s.independent},
         {"agents", s.agents},
         {"humans", s.humans},
         {"robots", s.robots},
         {"mobiles", s.mobiles},
         {"unavailable_agents", s.unavailable_agents},
         {"parts", s.parts},
         {"stations", s.stations},
         {"contingency_stations", s.contingency_stations},
         {"multi_agent_tasks", s.multi_agent_tasks},
         {"random_durations", s.random_durations},
         {"tasks_without_duration", s.tasks_without_duration},
         {"duration_sum", s.duration_sum}};
  if (s.critical_path) j["critical_path"] = *s.critical_path;
  return j;
}

Json cell(const model::Cell& c, const CellView& view) {
  Json j{{"name", c.name}, {"agents", agents(c)}};
  if (view.tree) j["tree"] = tree(c, view);
  if (view.state) j["state"] = state_of(c, *view.state);
  return j;
}

Json cell(const std::string& label, const model::Cell& c, const model::Summary& s, const model::Diagnostics& warnings,
          const CellView& view) {
  Json j{{"cell", label}, {"ok", true}, {"summary", summary(s)}};
  j.update(cell(c, view));
  j["diagnostics"] = diagnostics(warnings);
  return j;
}

Json conversion(const std::string& cell, const std::string& to, const std::vector<std::string>& written,
                const model::Diagnostics& warnings) {
  return {{"cell", cell}, {"ok", true}, {"to", to}, {"written", written}, {"diagnostics", diagnostics(warnings)}};
}

Json schedule_check(const std::string& cell, const std::string& schedule_file, const io::LoadedSchedule& file,
                    const model::Diagnostics& found) {
  const auto& s = file.schedule;
  return {{"cell", cell},
          {"schedule", schedule_file},
          {"ok", !found.has_errors()},
          {"format", file.format},
          {"tasks", s.assignments.size()},
          {"blocked", s.blocked.size()},
          {"makespan", s.makespan},
          {"errors", found.error_count()},
          {"diagnostics", diagnostics(found)}};
}

io::ScheduleFacts plan_facts(const PlanReport& p) {
  const auto& st = p.result.stats;
  return {{"time_to_first_s", st.time_to_first_s},
          {"time_to_best_s", st.time_to_best_s},
          {"total_s", st.total_s},
          {"nodes", static_cast<double>(st.nodes)},
          {"proven_by_exact_search", st.exhaustive ? 1.0 : 0.0},
          {"interrupted", p.interrupted ? 1.0 : 0.0},
          {"seed", static_cast<double>(p.seed)},
          {"products", static_cast<double>(p.products)},
          {"now", p.state.now},
          {"bound_critical_path", p.bounds.critical_path},
          {"bound_agent_load", p.bounds.agent_load},
          {"bound_fractional_load", p.bounds.fractional_load},
          {"bound_subtree", p.bounds.subtree},
          {"bound_weighted_load", p.bounds.weighted_load},
          {"bound_energetic", p.bounds.energetic},
          {"bound_one_machine", p.bounds.one_machine},
          {"bound_assignment_load", p.bounds.assignment_load},
          {"bound_propagation", p.bounds.propagation},
          {"checker_errors", static_cast<double>(p.checked.error_count())}};
}

bool complete(const schedule::Schedule& s, const model::Diagnostics& checked) {
  return !checked.has_errors() && s.blocked.empty() &&
         (s.status == schedule::Status::optimal || s.status == schedule::Status::feasible);
}

Json plan(const model::Cell& cell, const PlanReport& p) {
  Json j = io::schedule_document(cell, p.result.schedule, plan_facts(p));
  j["ok"] = complete(p.result.schedule, p.checked);
  j["diagnostics"] = diagnostics(p.checked);
  return j;
}

Json procedure_checks(const std::string& file, const std::string& cell, const std::vector<ProcedureCheck>& checks,
                      const model::Diagnostics& cell_warnings) {
  bool ok = true;
  Json list = Json::array();
  for (const auto& c : checks) {
    ok = ok && !c.found.has_errors();
    list.push_back({{"name", c.procedure.name},
                    {"operations", c.procedure.operations.size()},
                    {"ok", !c.found.has_errors()},
                    {"errors", c.found.error_count()},
                    {"warnings", c.found.warning_count()},
                    {"diagnostics", diagnostics(c.found)}});
  }
  return {{"file", file}, {"cell", cell}, {"ok", ok}, {"procedures", list}, {"diagnostics", diagnostics(cell_warnings)}};
}

Json diff(const procedure::Diff& d) {
  Json nodes = Json::array(), models = Json::array(), states = Json::array();
  for (const auto& n : d.added_nodes) {
    Json j = {{"path", n.path}, {"type", n.kind}, {"position", n.position}};
    if (n.agent) j["agent"] = *n.agent;
    if (n.duration) j["duration"] = *n.duration;
    nodes.push_back(std::move(j));
  }
  for (const auto& m : d.agent_models) models.push_back({{"task", m.task}, {"agent", m.agent}, {"duration", m.duration}});
  for (const auto& s : d.agent_states) {
    Json j = {{"agent", s.agent}, {"from", s.from}, {"to", s.to}};
    if (s.until) j["until"] = *s.until;
    states.push_back(std::move(j));
  }
  return {{"added_nodes", nodes}, {"agent_models", models}, {"agent_states", states}};
}

Json application(const std::string& file, const procedure::Procedure& procedure,
                 const procedure::ApplyResult& applied) {
  Json j{{"file", file}, {"procedure", procedure.name}, {"ok", true}, {"planning_node", applied.planning_node}};
  Json changes = diff(applied.diff);
  for (const char* key : {"added_nodes", "agent_models", "agent_states"}) j[key] = std::move(changes[key]);
  j["newly_blocked"] = applied.newly_blocked;
  j["newly_unblocked"] = applied.newly_unblocked;
  j["diagnostics"] = diagnostics(applied.warnings);
  return j;
}

Json extraction(const std::string& file, const procedure::Extraction& x) {
  Json skipped = Json::array();
  for (const auto& s : x.skipped)
    skipped.push_back({{"first_line", s.first_line}, {"last_line", s.last_line}, {"reason", s.reason}, {"text", s.excerpt}});
  Json names = Json::array();
  for (const auto& p : x.procedures) names.push_back(p.name);
  model::Diagnostics found;
  if (x.procedures.empty())
    found.error("no-procedure", "no procedure found", {file, 0, 0}, {},
                "the answer needs a `def NAME():` with toolset calls, a tree or an ops list");
  return {{"file", file},
          {"ok", !x.procedures.empty()},
          {"procedures", names},
          {"code", procedure::print_code(x.procedures)},
          {"skipped", skipped},
          {"notes", x.notes},
          {"diagnostics", diagnostics(found)}};
}

Json recovery(const contingency::Recovery& r, const model::Diagnostics& checked, bool interrupted) {
  const auto& s = r.plan.schedule;
  Json procedures = Json::array();
  for (const auto& d : r.diffs) procedures.push_back(diff(d));
  model::Diagnostics found = r.warnings;
  found.append(checked);
  return {{"ok", complete(s, checked)},  // as the exit code: blocked or unplanned work is not ok
          {"interrupted", interrupted},
          {"now", r.state.now},
          {"nominal_makespan", r.nominal_makespan},
          {"makespan", s.makespan},
          {"delta", r.delta()},
          {"delta_percent", r.delta_percent()},
          {"lower_bound", s.lower_bound},
          {"status", std::string(schedule::to_string(s.status))},
          {"derived_work", r.derived_work_s},
          {"separate_derived_work", r.separate_derived_work_s},
          {"added", {{"parents", r.parents}, {"undo", r.undo}, {"redo", r.redo}, {"recovery", r.recovery}}},
          {"undone_originals", r.undone_originals},
          {"redone_originals", r.redone_originals},
          {"blocked", blocked_text(r.cell, s)},
          {"notes", r.notes},
          {"procedures", procedures},
          {"diagnostics", diagnostics(found)}};
}

}  // namespace mend::report
