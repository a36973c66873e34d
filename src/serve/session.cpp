#include <mend/execute/pipeline.hpp>
#include <mend/io/scenario_io.hpp>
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
  model::Cell cell;
  model::Scenario scenario;
  repository::Repository& repo;
  const generate::Generator& generator;
  const generate::Generator& instruction_reader;
  SessionOptions options;
  std::optional<execute::Journal> journal;

  std::thread runner;
  mutable std::mutex m;
  mutable std::condition_variable changed;
  Phase phase = Phase::idle;
  bool paused = false, stopping = false;
  std::atomic<bool> cancel = false;  // the planner's and the pipeline's view of `stopping`
  double now = 0;
  std::size_t done = 0, total = 0;
  std::optional<double> makespan;
  std::vector<execute::TraceEvent> events;
  std::map<std::string, model::TaskStatus> status;  // by task name
  std::map<std::string, execute::NodeRole> roles;   // by node name
  std::optional<execute::PlanSnapshot> plan;
  std::vector<Review> reviews;
  std::deque<std::string> reported;  // events from outside, as sent, not yet taken by the run
  std::string outcome;
  // The moment of the contingency being handled, for the previews and edits.
  std::optional<model::Cell> detected_cell;
  std::optional<model::ExecutionState> detected_state;
  // When every candidate was rejected: what the expert is asked for, and the instruction once given.
  std::string instruction_wanted;
  std::optional<std::string> instruction;
  // The run thread's count of the executor's calls for events from outside, and the logged ones taken.
  std::size_t steps = 0, inputs_taken = 0;

  State(model::Cell c, model::Scenario s, repository::Repository& r, const generate::Generator& g,
        const generate::Generator& i, SessionOptions o, std::optional<execute::Journal> j)
      : cell(std::move(c)), scenario(std::move(s)), repo(r), generator(g), instruction_reader(i), options(std::move(o)),
        journal(std::move(j)) {}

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
      if (e.kind == "start") s.status[e.task] = model::TaskStatus::running;
      if (e.kind == "done") s.status[e.task] = model::TaskStatus::done;
      if (e.kind == "failed") s.status[e.task] = model::TaskStatus::failed;
      s.changed.notify_all();
    }
  };

  // Before the log's end the run replays it at full speed, taking its logged events from outside.
  bool replaying() const {
    return journal && (journal->replaying() || inputs_taken < journal->logged_inputs().size());
  }

  Status status_now() const {
    return {phase, now, done, total, makespan, events.size(),
            static_cast<std::size_t>(std::count_if(reviews.begin(), reviews.end(), [](const Review& r) { return !r.verdict; })),
            outcome, scenario.name, options.speed, instruction_wanted,
            journal ? std::optional<long long>(journal->id()) : std::nullopt};
  }

  // The expert's verdict on a candidate, from the inbox; the cell waits the real time it takes.
  execute::Verdict review(const generate::Candidate& c, const model::Contingency& contingency) {
    Review shown;
    {
      std::lock_guard lock(m);
      shown.makespan_before = makespan.value_or(0);
    }
    // Runs the planner, so without the lock (the moment does not change while a review waits).
    shown.preview = usecase::preview({&*detected_cell, &*detected_state, shown.makespan_before}, contingency,
                                     c.procedure, options.run.recover);
    std::unique_lock lock(m);
    Review& r = reviews.emplace_back(std::move(shown));
    r.id = reviews.size();
    r.contingency = contingency;
    r.code = c.code;
    r.score = c.score;
    r.notes = c.notes;
    r.implausible = c.implausible;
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
  // event comes in or the session stops. A replay does not wait: it ends where the next logged event from
  // outside came in.
  std::optional<double> advance(double from, double to) {
    std::unique_lock lock(m);
    if (stopping) return std::nullopt;
    if (replaying()) {
      const auto& inputs = journal->logged_inputs();
      if (inputs_taken < inputs.size()) return std::clamp(inputs[inputs_taken].at, from, to);
      if (std::isfinite(to)) return to;
    }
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

  // The events from outside the run takes at this step: the logged ones of the step, then (past the log)
  // those reported since, each logged before it takes effect.
  std::vector<model::ScenarioEvent> incoming(double at) {
    ++steps;
    std::unique_lock lock(m);
    const model::Cell& in_force = plan ? plan->cell : cell;
    std::vector<model::ScenarioEvent> out;
    if (journal) {
      const auto& inputs = journal->logged_inputs();
      for (; inputs_taken < inputs.size() && inputs[inputs_taken].step <= steps; ++inputs_taken)
        if (auto event = read_event(inputs[inputs_taken].text, in_force)) out.push_back(std::move(*event));
      if (replaying()) return out;
    }
    for (; !reported.empty(); reported.pop_front()) {
      auto event = read_event(reported.front(), in_force);
      if (!event) continue;  // read when it was reported; the cell in force changed since
      if (journal)
        if (auto logged = journal->record_input({steps, at, reported.front()}); !logged) {
          outcome = "the run log could not be written: " + logged.error().str();
          continue;
        }
      out.push_back(std::move(*event));
    }
    return out;
  }

  // The pipeline's answer; when it has none (every candidate rejected, or none confident), the expert is
  // asked for an instruction, and the instruction reader answers that, until one is approved.
  std::expected<execute::Approval, model::Error> procure(execute::RepositoryPipeline& pipeline, const model::Cell& c,
                                                         const model::ExecutionState& state,
                                                         const model::Contingency& k, const std::string& given) {
    {
      std::lock_guard lock(m);
      detected_cell = c;
      detected_state = state;
    }
    auto answer = pipeline(c, state, k, given);
    while (!answer && !cancel) {
      std::unique_lock lock(m);
      instruction_wanted = k.name + ": " + answer.error().message;
      phase = Phase::instruction;
      changed.notify_all();
      changed.wait(lock, [&] { return stopping || instruction.has_value(); });
      if (stopping) return answer;
      const std::string text = *instruction;
      instruction.reset();
      instruction_wanted.clear();
      phase = Phase::running;
      lock.unlock();
      answer = pipeline(c, state, k, text);
    }
    return answer;
  }

  void run() {
    execute::PipelineOptions pipeline_options{
        .reviewer = [this](const generate::Candidate& c, const model::Contingency& k) { return review(c, k); },
        .validate = options.run.recover.validate,
        .plan = options.run.recover.plan,
        .cancel = &cancel};
    if (journal)
      pipeline_options.on_approval = [this](const execute::Approval& a) { return journal->record_approval(a); };
    execute::RepositoryPipeline pipeline(repo, generator, instruction_reader, std::move(pipeline_options));
    execute::Procure ask = [this, &pipeline](const model::Cell& c, const model::ExecutionState& state,
                                             const model::Contingency& k, const std::string& given) {
      return procure(pipeline, c, state, k, given);
    };
    execute::RunOptions run_options = options.run;
    run_options.recover.plan.cancel = &cancel;
    run_options.advance = [this](double from, double to) { return advance(from, to); };
    run_options.incoming = [this](double at) { return incoming(at); };
    run_options.on_adopt = [this](const execute::PlanSnapshot& p) {
      std::lock_guard lock(m);
      plan = p;
    };
    run_options.on_handled = [this](const execute::HandledContingency& h) {
      std::lock_guard lock(m);
      for (const auto& c : h.contingencies) roles[c.failed] = execute::NodeRole::failed;
      for (const auto& [name, role] : h.added) roles[name] = role;
    };
    std::vector<execute::Observer*> observers;
    if (journal) {
      journal->prepare(run_options);
      ask = journal->procure(std::move(ask));
      observers.push_back(&*journal);
    }
    Feed feed(*this);
    observers.push_back(&feed);
    auto result = execute::run(cell, scenario, ask, run_options, observers);
    std::string logged;
    if (result && journal && !result->interrupted) {
      if (auto failed = journal->failure()) logged = *failed;
      else if (auto finished = journal->finish(*result); !finished) logged = finished.error().str();
    }
    std::lock_guard lock(m);
    if (!result) outcome = result.error().str();
    else outcome = result->complete ? "every task done" : result->stopped;
    if (!logged.empty()) outcome += "; " + logged;
    phase = result && result->interrupted ? Phase::stopped : Phase::finished;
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

Session::Session(model::Cell cell, model::Scenario scenario, repository::Repository& repo,
                 const generate::Generator& generator, const generate::Generator& instruction_reader,
                 SessionOptions options, std::optional<execute::Journal> journal)
    : state_(std::make_unique<State>(std::move(cell), std::move(scenario), repo, generator, instruction_reader,
                                     std::move(options), std::move(journal))) {}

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
  auto read = read_event(event, s.plan ? s.plan->cell : s.cell);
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
  auto checked = usecase::check_edit(std::move(*parsed), "the edit", contingency, at, s.options.run.recover);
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
  r.edited_code = procedure::print_code({checked->procedure});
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
  return {s.plan ? s.plan->cell : s.cell, s.status, s.roles};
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
    if (e.kind == "contingency") {
      if (!open) list.push_back({e.time, {}, {}, plan_before, std::nullopt});
      open = true;
      list.back().contingencies.push_back({e.task, e.agent, e.detail});
    } else if (e.kind == "procedure" && open) {
      list.back().procedures.push_back(e.detail);
    } else if (e.kind == "replan") {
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
  return s.repo.search({query, s.cell.name, repository::signals(query, s.cell), 10});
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
