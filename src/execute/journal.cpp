#include <mend/execute/journal.hpp>
#include <mend/execute/trace.hpp>
#include <mend/procedure/syntax.hpp>
#include <mend/schedule/status.hpp>

#include <nlohmann/json.hpp>

namespace mend::execute {
namespace {

using nlohmann::ordered_json;

model::Error log_error(std::string message) {
  model::Error e;
  e.kind = model::ErrorKind::unreadable;
  e.message = std::move(message);
  return e;
}

// The run's end, which is logged with its outcome (Journal::finish). An end in the log of a run that did not
// finish was written by an older mend when the run was interrupted; the run goes on past it.
bool is_end(std::string_view line) {
  try {
    const auto j = ordered_json::parse(line);
    return j.is_object() && parse_trace_kind(j.value("event", "")) == TraceKind::end;
  } catch (const nlohmann::json::exception&) {
    return false;  // compared as it is, and reported where it differs
  }
}

// Approval records of runs logged before the route was recorded say it only in their origin, in the words
// the pipeline wrote then.
ApprovalRoute route_of_older_record(std::string_view origin) {
  if (origin.starts_with("approved entry")) return ApprovalRoute::repository;
  return origin.find(", edited by ") != std::string_view::npos ? ApprovalRoute::edited : ApprovalRoute::generated;
}

}  // namespace

std::string plan_record(const schedule::Schedule& s) {
  ordered_json assignments = ordered_json::array();
  for (const auto& a : s.assignments)
    assignments.push_back({a.task.index(), a.agent.index(), a.start, a.end, model::to_string(a.origin)});
  ordered_json blocked = ordered_json::array();
  for (const auto& b : s.blocked) blocked.push_back({b.task.index(), b.reason});
  return ordered_json{{"status", schedule::to_string(s.status)}, {"makespan", s.makespan},
                      {"lower_bound", s.lower_bound}, {"assignments", assignments}, {"blocked", blocked}}
      .dump();
}

std::expected<schedule::Schedule, model::Error> read_plan_record(std::string_view body) {
  try {
    const auto j = ordered_json::parse(body);
    schedule::Schedule s;
    const auto status = schedule::parse_status(j.at("status").get<std::string>());
    if (!status) return std::unexpected(log_error("a logged plan has an unknown status"));
    s.status = *status;
    s.makespan = j.at("makespan").get<double>();
    s.lower_bound = j.at("lower_bound").get<double>();
    for (const auto& a : j.at("assignments")) {
      const auto origin = model::parse_task_status(a.at(4).get<std::string>());
      if (!origin) return std::unexpected(log_error("a logged plan has an unknown task status"));
      s.assignments.push_back({model::NodeId(a.at(0).get<std::uint32_t>()), model::AgentId(a.at(1).get<std::uint32_t>()),
                               a.at(2).get<double>(), a.at(3).get<double>(), *origin});
    }
    for (const auto& b : j.at("blocked"))
      s.blocked.push_back({model::NodeId(b.at(0).get<std::uint32_t>()), b.at(1).get<std::string>()});
    return s;
  } catch (const nlohmann::json::exception& e) {
    return std::unexpected(log_error(std::string("a logged plan cannot be read: ") + e.what()));
  }
}

std::string approval_record(const Approval& a) {
  return ordered_json{{"code", procedure::print_code({a.procedure})}, {"delay_s", a.delay_s}, {"origin", a.origin},
                      {"route", to_string(a.route)}}
      .dump();
}

std::expected<Approval, model::Error> read_approval_record(std::string_view body) {
  try {
    const auto j = ordered_json::parse(body);
    auto parsed = procedure::parse_code(j.at("code").get<std::string>(), {"logged approval"});
    if (!parsed || parsed->size() != 1)
      return std::unexpected(log_error("a logged approval holds no readable procedure" +
                                       (parsed ? std::string() : ": " + parsed.error().message)));
    Approval a{std::move(parsed->front()), j.at("delay_s").get<double>(), j.at("origin").get<std::string>()};
    if (!j.contains("route")) {
      a.route = route_of_older_record(a.origin);
      return a;
    }
    const auto route = parse_approval_route(j.at("route").get<std::string>());
    if (!route) return std::unexpected(log_error("a logged approval has an unknown route (written by a newer mend?)"));
    a.route = *route;
    return a;
  } catch (const nlohmann::json::exception& e) {
    return std::unexpected(log_error(std::string("a logged approval cannot be read: ") + e.what()));
  }
}

std::expected<Journal, model::Error> Journal::start(repository::Repository& repo, std::string header) {
  // Locked before the new run is committed, so no other process can take it up first.
  std::optional<Journal> started;
  auto stored = repo.transaction([&]() -> std::expected<void, model::Error> {
    auto id = repo.start_run(header);
    if (!id) return std::unexpected(id.error());
    auto lock = repo.lock_run(*id);
    if (!lock) return std::unexpected(lock.error());
    started.emplace(Journal(repo, *id, std::move(header), std::move(*lock)));
    return {};
  });
  if (!stored) return std::unexpected(stored.error());
  return std::move(*started);
}

std::expected<Journal, model::Error> Journal::resume(repository::Repository& repo, repository::RunId id) {
  // Held before the log is read: a second process resuming the run stops here, before it reads or writes.
  auto lock = repo.lock_run(id);
  if (!lock) return std::unexpected(lock.error());
  auto stored = repo.run(id);
  if (!stored) return std::unexpected(stored.error());
  if (stored->finished_at) {
    model::Error e;
    e.kind = model::ErrorKind::unreadable;  // like a run that is not there: nothing to read
    e.message = "run " + std::to_string(id) + " finished at " + *stored->finished_at + " (" + stored->outcome +
                "): there is nothing to resume; start a new run instead";
    return std::unexpected(std::move(e));
  }
  Journal j(repo, id, std::move(stored->header), std::move(*lock));
  for (auto& r : stored->records) {
    const std::string where = "run " + std::to_string(id) + ", record " + std::to_string(r.seq) + ": ";
    if (r.kind == "event") {
      if (!is_end(r.body)) j.events_.push_back(std::move(r.body));
    } else if (r.kind == "plan") {
      auto plan = read_plan_record(r.body);
      if (!plan) return std::unexpected(log_error(where + plan.error().message));
      j.plans_.push_back(std::move(*plan));
    } else if (r.kind == "injection") {
      j.injections_.push_back(std::move(r.body));
    } else if (r.kind == "approval") {
      auto approval = read_approval_record(r.body);
      if (!approval) return std::unexpected(log_error(where + approval.error().message));
      j.approvals_.push_back(std::move(*approval));
    } else {
      return std::unexpected(log_error(where + "unknown kind '" + r.kind + "' (written by a newer mend?)"));
    }
  }
  return j;
}

std::expected<void, model::Error> Journal::append(std::string_view kind, const std::string& body) {
  return repo_->append_run_record(id_, kind, body);
}

void Journal::prepare(RunOptions& options) {
  options.logged_plans = plans_;
  options.on_plan = [this](const schedule::Schedule& s) { return append("plan", plan_record(s)); };
}

Procure Journal::procure(Procure inner) {
  return [this, inner = std::move(inner)](const model::Cell& cell, const model::ExecutionState& state,
                                          const model::Contingency& contingency,
                                          const std::string& instruction) -> std::expected<Approval, model::Error> {
    if (approvals_given_ < approvals_.size()) return approvals_[approvals_given_++];
    return inner(cell, state, contingency, instruction);
  };
}

std::expected<void, model::Error> Journal::record_approval(const Approval& approval) {
  if (auto appended = append("approval", approval_record(approval)); !appended) return appended;
  ++approvals_given_;
  return {};
}

std::expected<void, model::Error> Journal::record_injection(const std::string& body) {
  return append("injection", body);
}

void Journal::on(const TraceEvent& event) {
  if (failure_) return;
  const std::string line = trace_line(event);
  // The end waits for the outcome (finish): a run stopped before its end (Ctrl-C, an output that failed)
  // has not ended, and its resumed run goes on from there.
  if (event.kind == TraceKind::end) {
    end_ = line;
    return;
  }
  if (events_seen_ < events_.size()) {
    if (events_[events_seen_] != line)
      failure_ = "the resumed run differs from its log at event " + std::to_string(events_seen_ + 1) + ": logged " +
                 events_[events_seen_] + ", now " + line +
                 " (was the run started by another version of mend?); the log is left as it was";
    ++events_seen_;
    return;
  }
  ++events_seen_;
  if (auto appended = append("event", line); !appended)
    failure_ = "the run log could not be written, so the run stopped: " + appended.error().str();
}

std::expected<void, model::Error> Journal::finish(const RunResult& result) {
  if (failure_) return {};
  if (events_seen_ < events_.size())
    return std::unexpected(log_error("the resumed run ended after " + std::to_string(events_seen_) +
                                     " events, but its log holds " + std::to_string(events_.size()) +
                                     "; the log is left as it was"));
  return repo_->transaction([&]() -> std::expected<void, model::Error> {
    if (end_)
      if (auto appended = append("event", *end_); !appended) return appended;
    return repo_->finish_run(id_, result.complete ? "every task done" : "stopped: " + result.stopped);
  });
}

}  // namespace mend::execute
