#include <mend/execute/pipeline.hpp>
#include <mend/io/scenario_io.hpp>
#include <mend/usecase/cell_input.hpp>
#include <mend/procedure/syntax.hpp>
#include <mend/repository/examples.hpp>
#include <mend/serve/session.hpp>

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>

namespace mend::serve {
namespace {

using Clock = std::chrono::steady_clock;

// An event in the scenario's event form, read against the cell in force (its `at` is the run's to set).
std::expected<model::ScenarioEvent, model::Error> read_event(const std::string& text, const model::Cell& cell) {
  auto doc = io::parse_document(text, io::Syntax::json, "request");
  if (!doc) return std::unexpected(doc.error());
  if (doc->is_map() && !doc->has("at")) model::put(*doc, "at", model::scalar_value("0", false));
  model::Value list = model::sequence_value();
  list.items.push_back(std::move(*doc));
  model::Value wrapper = model::map_value();
  model::put(wrapper, "events", std::move(list));
  auto read = io::scenario_from_document(wrapper, cell, "request");
  if (!read) return std::unexpected(read.error());
  return read->events.front();
}

bool going(Phase p) { return p != Phase::idle && p != Phase::finished && p != Phase::stopped; }

Refusal refusal(Refusal::Kind kind, std::string message, std::string fix = {}) {
  return {kind, std::move(message), std::move(fix), {}};
}

}  // namespace

std::string_view to_string(Phase phase) {
  switch (phase) {
    case Phase::idle: return "idle";
    case Phase::running: return "running";
    case Phase::paused: return "paused";
    case Phase::review: return "review";
    case Phase::instruction: return "instruction";
    case Phase::finished: return "finished";
    case Phase::stopped: return "stopped";
  }
  return "idle";
}

std::string_view to_string(ReviewState state) {
  switch (state) {
    case ReviewState::waiting: return "waiting";
    case ReviewState::approved: return "approved";
    case ReviewState::rejected: return "rejected";
    case ReviewState::edited: return "edited";
  }
  return "waiting";
}

ReviewState Review::state() const {
  if (!verdict) return ReviewState::waiting;
  return verdict->edited ? ReviewState::edited : verdict->approve ? ReviewState::approved : ReviewState::rejected;
}

struct Session::State {
  usecase::RunSession run_session;
  repository::Repository& repo;
  SessionOptions options;
  contingency::RecoverOptions recover;  // for the previews and edits: the run's planner and validation options

  std::thread runner;
  mutable std::mutex m;
  mutable std::condition_variable changed;
  Phase phase = Phase::idle;
  bool paused = false, stopping = false;
  std::atomic<bool> cancel = false;  // the run's view of `stopping`
  double now = 0;
  std::size_t done = 0, total = 0;
  std::optional<double> makespan;
  std::vector<execute::TraceEvent> events;
  std::optional<execute::PlanSnapshot> plan;  // in force; its state is kept up to date by the trace
  // The nodes' roles: the last recovery's by path in the plan's cell; the earlier ones' by name, since a later
  // recovery may move a node (a split) but keeps its name.
  execute::NodeRoles last_roles;
  std::map<std::string, execute::NodeRole> earlier_roles;
  std::vector<Review> reviews;
  std::deque<std::string> reported;  // events from outside, as sent, not yet taken by the run
  std::string outcome;
  // The moment of the contingency being handled, for the previews and edits.
  std::optional<model::Cell> detected_cell;
  std::optional<model::ExecutionState> detected_state;
  // When every candidate was rejected: what the expert is asked for, and the instruction once given.
  std::string instruction_wanted;
  std::optional<std::string> instruction;

  State(usecase::RunSession r, repository::Repository& repo_, SessionOptions o)
      : run_session(std::move(r)), repo(repo_), options(o) {
    recover.plan.time_limit_s = run_session.request().time_limit_s;
    recover.validate = usecase::validate_options(run_session.request().compat);
  }

  const model::Cell& cell_in_force() const { return plan ? plan->cell : run_session.cell(); }

  struct Feed final : execute::Observer {
    State& s;
    explicit Feed(State& state) : s(state) {}
    void on(const execute::TraceEvent& e) override {
      std::lock_guard lock(s.m);
      s.events.push_back(e);
      s.now = e.time;
      s.done = e.done;
      s.total = e.total;
      if (e.makespan) s.makespan = e.makespan;
      if (s.plan) follow(*s.plan, e);
      s.changed.notify_all();
    }
    // What a task's start, end or failure changes in the state of the plan in force.
    static void follow(execute::PlanSnapshot& plan, const execute::TraceEvent& e) {
      using execute::TraceKind;
      plan.state.now = e.time;
      if (e.kind != TraceKind::start && e.kind != TraceKind::done && e.kind != TraceKind::failed) return;
      const auto task = plan.cell.find_node(e.task);
      if (!task) return;
      model::TaskProgress& p = plan.state.tasks[*task];
      if (e.kind == TraceKind::start) {
        p = {model::TaskStatus::running, plan.cell.find_agent(e.agent).value_or(p.agent), e.time, std::nullopt};
        return;
      }
      p.status = e.kind == TraceKind::done ? model::TaskStatus::done : model::TaskStatus::failed;
      p.end = e.time;
    }
  };

  Status status_now() const {
    return {phase, now, done, total, makespan, events.size(),
            static_cast<std::size_t>(std::count_if(reviews.begin(), reviews.end(), [](const Review& r) { return !r.verdict; })),
            outcome, run_session.scenario().name, options.speed, instruction_wanted, run_session.id()};
  }

  // The expert's verdict on a candidate, from the inbox; the cell waits the real time it takes.
  execute::Verdict review(const generate::Candidate& c, const model::Contingency& contingency) {
    Review shown{.contingency = contingency, .candidate = c};
    {
      std::lock_guard lock(m);
      shown.makespan_before = makespan.value_or(0);
    }
    // Runs the planner, so without the lock (the moment does not change while a review waits).
    shown.preview = usecase::preview({&*detected_cell, &*detected_state, shown.makespan_before}, contingency,
                                     c.procedure, recover);
    std::unique_lock lock(m);
    Review& r = reviews.emplace_back(std::move(shown));
    r.id = reviews.size();
    r.asked = Clock::now();
    const std::size_t id = r.id;
    phase = Phase::review;
    changed.notify_all();
    changed.wait(lock, [&] { return stopping || reviews[id - 1].verdict.has_value(); });
    phase = stopping ? Phase::stopped : Phase::running;
    if (!reviews[id - 1].verdict) return {false, "console", "the console was stopped", 0};
    execute::Verdict v = *reviews[id - 1].verdict;
    v.delay_s = std::chrono::duration<double>(Clock::now() - reviews[id - 1].asked).count() * options.speed;
    return v;
  }

  // Paces the cell clock at `speed` cell seconds per wall second; holds while paused; ends early when an
  // event comes in or the session stops. (A run replaying its log is not paced.)
  std::optional<double> advance(double from, double to) {
    std::unique_lock lock(m);
    auto start = Clock::now();
    double reached = from;
    for (;;) {
      if (stopping) return std::nullopt;
      if (paused) {
        phase = Phase::paused;
        changed.wait(lock, [&] { return stopping || !paused; });
        phase = Phase::running;
        start = Clock::now();
        from = reached;
        continue;
      }
      reached = from + std::chrono::duration<double>(Clock::now() - start).count() * options.speed;
      if (reached >= to) return to;
      if (!reported.empty()) return reached;
      const double wait_s = std::min(0.1, (to - reached) / options.speed);
      changed.wait_for(lock, std::chrono::duration<double>(wait_s));
      now = std::max(now, std::min(reached, to));
    }
  }

  // The events reported since the last step, read against the cell in force (the run logs them).
  std::vector<model::ScenarioEvent> incoming() {
    std::lock_guard lock(m);
    std::vector<model::ScenarioEvent> out;
    for (; !reported.empty(); reported.pop_front())
      if (auto event = read_event(reported.front(), cell_in_force())) out.push_back(std::move(*event));
    return out;
  }

  // When the pipeline has no procedure (every candidate rejected, or none confident): the expert's
  // instruction for the instruction reader; nothing once the console stops.
  std::optional<std::string> ask_instruction(const model::Contingency& k, const model::Error& why) {
    std::unique_lock lock(m);
    instruction_wanted = k.name + ": " + why.message;
    phase = Phase::instruction;
    changed.notify_all();
    changed.wait(lock, [&] { return stopping || instruction.has_value(); });
    instruction_wanted.clear();
    if (stopping) return std::nullopt;
    const std::string text = *instruction;
    instruction.reset();
    phase = Phase::running;
    return text;
  }

  void run() {
    Feed feed(*this);
    usecase::RunHooks hooks;
    hooks.reviewer = [this](const generate::Candidate& c, const model::Contingency& k) { return review(c, k); };
    hooks.on_detection = [this](const model::Cell& c, const model::ExecutionState& state, const model::Contingency&) {
      std::lock_guard lock(m);
      detected_cell = c;
      detected_state = state;
    };
    hooks.instruction = [this](const model::Contingency& k, const model::Error& why) { return ask_instruction(k, why); };
    hooks.advance = [this](double from, double to) { return advance(from, to); };
    hooks.incoming = [this](double) { return incoming(); };
    hooks.on_adopt = [this](const execute::PlanSnapshot& p) {
      std::lock_guard lock(m);
      plan = p;
    };
    hooks.on_handled = [this](const execute::HandledContingency& h) {
      std::lock_guard lock(m);
      const model::Cell& before = h.before.cell;  // the cell the previous recovery's paths are in
      for (std::uint32_t i = 0; i < before.nodes.size(); ++i) {
        const auto role = last_roles.find(before.path(model::NodeId(i)));
        if (role != last_roles.end()) earlier_roles[before.nodes[i].name] = role->second;
      }
      last_roles = h.roles;
    };
    hooks.observers = {&feed};
    hooks.cancel = &cancel;
    auto ran = run_session.run(hooks);
    std::lock_guard lock(m);
    if (!ran) outcome = (ran.error().input.empty() ? "" : ran.error().input + ": ") + ran.error().error.str();
    else outcome = ran->result.complete ? "every task done" : ran->result.stopped;
    phase = ran && ran->result.interrupted ? Phase::stopped : Phase::finished;
    changed.notify_all();
  }

  Answer<std::size_t> waiting(std::size_t id) const {
    if (id == 0 || id > reviews.size())
      return std::unexpected(refusal(Refusal::Kind::not_found,
                                     "there is no review " + (id ? std::to_string(id) : "of that number"),
                                     "GET /api/reviews lists them"));
    const Review& r = reviews[id - 1];
    if (r.verdict)
      return std::unexpected(refusal(Refusal::Kind::conflict, "review " + std::to_string(id) +
                                                                  " was already decided by " + r.verdict->reviewer));
    return id;
  }
};

Session::Session(usecase::RunSession run, repository::Repository& repo, SessionOptions options)
    : state_(std::make_unique<State>(std::move(run), repo, options)) {}

Session::~Session() {
  stop();
  if (state_->runner.joinable()) state_->runner.join();
}

Answer<Status> Session::start() {
  State& s = *state_;
  std::lock_guard lock(s.m);
  if (s.phase != Phase::idle)
    return std::unexpected(refusal(Refusal::Kind::conflict,
                                   "the run was already started (" + std::string(to_string(s.phase)) + ")"));
  s.phase = Phase::running;
  s.runner = std::thread([&s] { s.run(); });
  s.changed.notify_all();
  return s.status_now();
}

Answer<Status> Session::pause(bool pause) {
  State& s = *state_;
  std::lock_guard lock(s.m);
  if (!going(s.phase))
    return std::unexpected(
        refusal(Refusal::Kind::conflict, "the run is not going (" + std::string(to_string(s.phase)) + ")"));
  s.paused = pause;
  s.changed.notify_all();
  return s.status_now();
}

Status Session::stop() {
  State& s = *state_;
  std::lock_guard lock(s.m);
  s.stopping = true;
  s.cancel = true;
  s.changed.notify_all();
  return s.status_now();
}

Answer<double> Session::report(const std::string& event) {
  State& s = *state_;
  std::lock_guard lock(s.m);
  auto read = read_event(event, s.cell_in_force());
  if (!read) return std::unexpected(refusal(Refusal::Kind::malformed, read.error().str(), "see docs/run.md for the event form"));
  if (!going(s.phase))
    return std::unexpected(refusal(Refusal::Kind::conflict,
                                   "the run is not going (" + std::string(to_string(s.phase)) + ")", "start it first"));
  s.reported.push_back(event);
  s.changed.notify_all();
  return s.now;
}

Answer<Review> Session::decide(std::size_t id, bool approve, const std::string& reviewer, const std::string& reason) {
  State& s = *state_;
  std::lock_guard lock(s.m);
  auto open = s.waiting(id);
  if (!open) return std::unexpected(open.error());
  Review& r = s.reviews[id - 1];
  r.verdict = execute::Verdict{approve, reviewer,
                               reason.empty() ? (approve ? "approved in the console" : "rejected in the console") : reason, 0};
  s.changed.notify_all();
  return r;
}

Answer<Review> Session::edit(std::size_t id, const std::string& code, const std::string& reviewer,
                             const std::string& reason) {
  State& s = *state_;
  model::Contingency contingency;
  usecase::Moment at;
  std::optional<model::Cell> at_cell;
  std::optional<model::ExecutionState> at_state;
  {
    std::lock_guard lock(s.m);
    auto open = s.waiting(id);
    if (!open) return std::unexpected(open.error());
    contingency = s.reviews[id - 1].contingency;
    at.makespan_before = s.reviews[id - 1].makespan_before;
    at_cell = s.detected_cell;
    at_state = s.detected_state;
  }
  auto parsed = procedure::parse(code, procedure::detect_syntax(code), {"edit"});
  if (!parsed)
    return std::unexpected(refusal(Refusal::Kind::malformed, parsed.error().str(), "correct the code at the place named"));
  at.cell = &*at_cell;
  at.state = &*at_state;
  // Checked and re-planned without the lock (the moment does not change while a review waits).
  auto checked = usecase::check_edit(std::move(*parsed), "the edit", contingency, at, s.recover);
  if (!checked) {
    const bool findings = !checked.error().details.items.empty();
    return std::unexpected(Refusal{Refusal::Kind::invalid, checked.error().message + "; nothing was approved",
                                   findings ? "correct the findings and send it again" : "change it so that it applies",
                                   checked.error().details});
  }
  std::lock_guard lock(s.m);
  auto open = s.waiting(id);
  if (!open) return std::unexpected(open.error());
  Review& r = s.reviews[id - 1];
  r.edited = generate::Candidate{.procedure = checked->procedure,
                                 .code = procedure::print_code({checked->procedure}),
                                 .diagnostics = std::move(checked->warnings),
                                 .score = r.candidate.score,
                                 .notes = {"changed by " + reviewer + " from candidate " + std::to_string(id)},
                                 .example_id = r.candidate.example_id};
  r.edited_preview = std::move(*checked->preview);
  r.verdict = execute::Verdict{true, reviewer, reason.empty() ? "edited and approved in the console" : reason, 0,
                               std::move(checked->procedure)};
  s.changed.notify_all();
  return r;
}

Answer<void> Session::instruct(const std::string& text) {
  State& s = *state_;
  std::lock_guard lock(s.m);
  if (s.instruction_wanted.empty() || s.instruction)
    return std::unexpected(refusal(Refusal::Kind::conflict, "no instruction is asked for now",
                                   "write one when the status says instruction_wanted"));
  s.instruction = text;
  s.changed.notify_all();
  return {};
}

Status Session::status() const {
  std::lock_guard lock(state_->m);
  return state_->status_now();
}

CellView Session::cell() const {
  const State& s = *state_;
  std::lock_guard lock(s.m);
  if (!s.plan) return {s.run_session.cell(), {}, {}};
  execute::PlanSnapshot p = *s.plan;
  p.state.now = s.now;
  execute::NodeRoles roles = s.last_roles;
  for (std::uint32_t i = 0; i < p.cell.nodes.size(); ++i) {
    const auto earlier = s.earlier_roles.find(p.cell.nodes[i].name);
    if (earlier != s.earlier_roles.end()) roles.try_emplace(p.cell.path(model::NodeId(i)), earlier->second);
  }
  return {std::move(p.cell), std::move(p.state), std::move(roles)};
}

std::optional<execute::PlanSnapshot> Session::plan() const {
  const State& s = *state_;
  std::lock_guard lock(s.m);
  if (!s.plan) return std::nullopt;
  execute::PlanSnapshot p = *s.plan;
  p.state.now = s.now;
  return p;
}

std::vector<execute::TraceEvent> Session::events(std::size_t since) const {
  const State& s = *state_;
  std::lock_guard lock(s.m);
  return {s.events.begin() + static_cast<std::ptrdiff_t>(std::min(since, s.events.size())), s.events.end()};
}

std::vector<Review> Session::reviews() const {
  std::lock_guard lock(state_->m);
  return state_->reviews;
}

std::vector<Handling> Session::handlings() const {
  const State& s = *state_;
  std::lock_guard lock(s.m);
  std::vector<Handling> list;
  std::optional<double> plan_before;
  bool open = false;
  for (const auto& e : s.events) {
    if (e.kind == execute::TraceKind::contingency) {
      if (!open) list.push_back({e.time, {}, {}, plan_before, std::nullopt});
      open = true;
      list.back().contingencies.push_back({e.task, e.agent, e.detail});
    } else if (e.kind == execute::TraceKind::procedure && open) {
      list.back().procedures.push_back(e.detail);
    } else if (e.kind == execute::TraceKind::replan) {
      if (open) list.back().plan_after = e.makespan;
      open = false;
      plan_before = e.makespan;
    }
  }
  return list;
}

std::expected<std::vector<repository::Match>, model::Error> Session::search(const std::string& words) const {
  const State& s = *state_;
  model::Contingency query{.name = words, .description = words};
  std::lock_guard lock(s.m);
  const model::Cell& cell = s.run_session.cell();
  return s.repo.search({query, cell.name, repository::signals(query, cell), 10});
}

bool Session::stopping() const {
  std::lock_guard lock(state_->m);
  return state_->stopping;
}

void Session::wait(const std::atomic<bool>* interrupted) const {
  const State& s = *state_;
  std::unique_lock lock(s.m);
  while (!s.stopping && !(interrupted && interrupted->load())) s.changed.wait_for(lock, std::chrono::milliseconds(200));
}

void Session::wait_change(std::chrono::milliseconds timeout) const {
  std::unique_lock lock(state_->m);
  state_->changed.wait_for(lock, timeout);
}

}  // namespace mend::serve
