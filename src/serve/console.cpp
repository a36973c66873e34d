#include <mend/contingency/recover.hpp>
#include <mend/execute/pipeline.hpp>
#include <mend/execute/trace.hpp>
#include <mend/io/scenario_io.hpp>
#include <mend/io/schedule_io.hpp>
#include <mend/procedure/syntax.hpp>
#include <mend/report/json.hpp>
#include <mend/report/text.hpp>
#include <mend/repository/examples.hpp>
#include <mend/serve/console.hpp>
#include <mend/serve/http_server.hpp>
#include <mend/viz/gantt.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

namespace mend::serve {
namespace {

using Json = nlohmann::ordered_json;
using Clock = std::chrono::steady_clock;

// What approving a procedure would do, worked out before the expert decides: the structural diff and the
// re-plan, or why it would not apply.
struct Preview {
  std::vector<std::string> diff;
  std::optional<double> makespan_after;
  std::string problem;
};

// A generated procedure waiting in the inbox for an expert.
struct Review {
  std::size_t id = 0;
  model::Contingency contingency;
  std::string code;
  double score = 0;
  std::vector<std::string> notes;
  std::vector<std::string> implausible;  // plausibility findings, for the expert to weigh
  std::optional<execute::Verdict> verdict;
  Clock::time_point asked;
  double makespan_before = 0;
  Preview preview;
  // The expert's changed version, when the verdict approved an edit.
  std::string edited_code;
  Preview edited_preview;
};

Json preview_json(const Preview& p) {
  Json j{{"diff", p.diff}, {"makespan_after", p.makespan_after ? Json(*p.makespan_after) : Json()}};
  if (!p.problem.empty()) j["preview_problem"] = p.problem;
  return j;
}

// JSON text of an answer. Refusals may quote what the client sent, which need not be UTF-8: such bytes
// become U+FFFD rather than an exception.
std::string text_of(const Json& body) { return body.dump(-1, ' ', false, Json::error_handler_t::replace); }

void reply(http::Response& res, int status, const Json& body) {
  res.status = status;
  res.set_content(text_of(body), "application/json");
}

void refuse(http::Response& res, int status, const std::string& message, const std::string& fix = {}) {
  Json body{{"error", message}};
  if (!fix.empty()) body["fix"] = fix;
  reply(res, status, body);
}

// A whole number written in decimal digits only, within range; nothing else.
std::optional<std::size_t> whole_number(std::string_view text) {
  std::size_t n = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), n);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return n;
}

Json node_json(const model::Cell& cell, model::NodeId id, const std::map<std::string, std::string>& status) {
  const auto& n = cell.node(id);
  Json j{{"id", n.name}, {"kind", model::to_string(n.kind)}};
  if (n.kind == model::NodeKind::atomic) {
    const auto s = status.find(n.name);
    j["status"] = s == status.end() ? "pending" : s->second;
  } else {
    Json kids = Json::array();
    for (model::NodeId c : n.children) kids.push_back(node_json(cell, c, status));
    j["children"] = std::move(kids);
  }
  return j;
}

}  // namespace

struct Console::State {
  model::Cell cell;
  model::Scenario scenario;
  repository::Repository& repo;
  const generate::Generator& generator;
  const generate::Generator& instruction_reader;
  ConsoleOptions options;

  http::Server server;
  std::thread runner;
  std::mutex m;
  std::condition_variable changed;
  std::string phase = "idle";  // idle | running | paused | review | finished | stopped
  bool paused = false, stopping = false;
  double now = 0;
  std::size_t done = 0, total = 0;
  std::optional<double> makespan;
  std::vector<Json> events;  // the trace, each with its sequence number
  std::map<std::string, std::string> status;  // by task name
  std::optional<execute::PlanSnapshot> plan;
  std::vector<Review> reviews;
  std::deque<model::ScenarioEvent> injected;
  std::string outcome;
  // The moment of the contingency being handled, for the previews.
  std::optional<model::Cell> detected_cell;
  std::optional<model::ExecutionState> detected_state;
  // When every candidate was rejected: what the expert is asked for, and the instruction once given.
  std::string instruction_wanted;
  std::optional<std::string> instruction;

  State(model::Cell c, model::Scenario s, repository::Repository& r, const generate::Generator& g,
        const generate::Generator& i, ConsoleOptions o)
      : cell(std::move(c)), scenario(std::move(s)), repo(r), generator(g), instruction_reader(i), options(std::move(o)),
        server(options.limits) {}

  // --- the run, in its own thread -------------------------------------------------------------------

  struct Feed final : execute::Observer {
    State& s;
    explicit Feed(State& state) : s(state) {}
    void on(const execute::TraceEvent& e) override {
      std::lock_guard lock(s.m);
      Json j = Json::parse(execute::trace_line(e));
      j["seq"] = s.events.size() + 1;
      s.events.push_back(std::move(j));
      s.now = e.time;
      s.done = e.done;
      s.total = e.total;
      if (e.makespan) s.makespan = e.makespan;
      if (e.kind == execute::TraceKind::start) s.status[e.task] = "running";
      if (e.kind == execute::TraceKind::done) s.status[e.task] = "done";
      if (e.kind == execute::TraceKind::failed) s.status[e.task] = "failed";
      s.changed.notify_all();
    }
  };

  // The re-plan if `procedure` were applied at the moment of detection. Runs the planner, so it is called
  // without holding the lock (the moment does not change while a review waits).
  Preview preview(const model::Cell& at_cell, const model::ExecutionState& at_state, double makespan_before,
                  const model::Contingency& contingency, const procedure::Procedure& procedure) const {
    contingency::RecoverOptions recover = options.run.recover;
    recover.nominal_makespan = makespan_before;
    Preview p;
    auto what_if = contingency::recover(at_cell, at_state, {{contingency, procedure}}, recover);
    if (what_if) {
      for (const auto& d : what_if->diffs)
        for (auto& line : report::diff_lines(d)) p.diff.push_back(std::move(line));
      p.makespan_after = what_if->plan.schedule.makespan;
    } else {
      p.problem = what_if.error().str();
    }
    return p;
  }

  // The expert's verdict on a candidate, from the inbox; the cell waits the real time it takes.
  execute::Verdict review(const generate::Candidate& c, const model::Contingency& contingency) {
    Review shown;
    {
      std::lock_guard lock(m);
      shown.makespan_before = makespan.value_or(0);
    }
    shown.preview = preview(*detected_cell, *detected_state, shown.makespan_before, contingency, c.procedure);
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
    phase = "review";
    changed.notify_all();
    changed.wait(lock, [&] { return stopping || reviews[id - 1].verdict.has_value(); });
    phase = stopping ? "stopped" : "running";
    if (!reviews[id - 1].verdict) return {false, "console", "the console was stopped", 0};
    execute::Verdict v = *reviews[id - 1].verdict;
    v.delay_s = std::chrono::duration<double>(Clock::now() - reviews[id - 1].asked).count() * options.speed;
    return v;
  }

  // Paces the cell clock at `speed` cell seconds per wall second; holds while paused; ends early when an
  // event comes in or the console stops.
  std::optional<double> advance(double from, double to) {
    std::unique_lock lock(m);
    auto start = Clock::now();
    double reached = from;
    for (;;) {
      if (stopping) return std::nullopt;
      if (paused) {
        phase = "paused";
        changed.wait(lock, [&] { return stopping || !paused; });
        phase = "running";
        start = Clock::now();
        from = reached;
        continue;
      }
      reached = from + std::chrono::duration<double>(Clock::now() - start).count() * options.speed;
      if (reached >= to) return to;
      if (!injected.empty()) return reached;
      const double wait_s = std::min(0.1, (to - reached) / options.speed);
      changed.wait_for(lock, std::chrono::duration<double>(wait_s));
      now = std::max(now, std::min(reached, to));
    }
  }

  // The pipeline's answer; when it has none (every candidate rejected, or none confident), the expert is
  // asked for an instruction in the console, and the instruction reader answers that, until one is approved.
  std::expected<execute::Approval, model::Error> procure(execute::RepositoryPipeline& pipeline, const model::Cell& c,
                                                         const model::ExecutionState& state,
                                                         const model::Contingency& k, const std::string& given) {
    {
      std::lock_guard lock(m);
      detected_cell = c;
      detected_state = state;
    }
    auto answer = pipeline(c, state, k, given);
    while (!answer) {
      std::unique_lock lock(m);
      instruction_wanted = k.name + ": " + answer.error().message;
      phase = "instruction";
      changed.notify_all();
      changed.wait(lock, [&] { return stopping || instruction.has_value(); });
      if (stopping) return answer;
      const std::string text = *instruction;
      instruction.reset();
      instruction_wanted.clear();
      phase = "running";
      lock.unlock();
      answer = pipeline(c, state, k, text);
    }
    return answer;
  }

  void run() {
    execute::RepositoryPipeline pipeline(
        repo, generator, instruction_reader,
        {.reviewer = [this](const generate::Candidate& c, const model::Contingency& k) { return review(c, k); },
         .validate = options.run.recover.validate});
    const execute::Procure ask = [this, &pipeline](const model::Cell& c, const model::ExecutionState& state,
                                                   const model::Contingency& k, const std::string& given) {
      return procure(pipeline, c, state, k, given);
    };
    execute::RunOptions run_options = options.run;
    run_options.advance = [this](double from, double to) { return advance(from, to); };
    run_options.incoming = [this](double) {
      std::lock_guard lock(m);
      std::vector<model::ScenarioEvent> out(injected.begin(), injected.end());
      injected.clear();
      return out;
    };
    run_options.on_adopt = [this](const execute::PlanSnapshot& p) {
      std::lock_guard lock(m);
      plan = p;
    };
    Feed feed(*this);
    auto result = execute::run(cell, scenario, ask, run_options, {&feed});
    std::lock_guard lock(m);
    if (!result) outcome = result.error().str();
    else outcome = result->complete ? "every task done" : result->stopped;
    phase = result && result->interrupted ? "stopped" : "finished";
    changed.notify_all();
  }

  // --- the API ----------------------------------------------------------------------------------------

  // The caller's token when it may do what needs `role`; otherwise answers 401 or 403 and gives null.
  const Token* allowed(const http::Request& req, http::Response& res, Role role) {
    const std::string header = req.get_header_value("Authorization");
    const Token* t = header.starts_with("Bearer ") ? authenticate(options.tokens, header.substr(7)) : nullptr;
    if (!t) {
      res.set_header("WWW-Authenticate", "Bearer");
      refuse(res, 401, "no valid token", "send Authorization: Bearer <your token>");
      return nullptr;
    }
    if (!allows(t->role, role)) {
      const std::string has(to_string(t->role));
      refuse(res, 403, (has == "viewer" ? "a " : "an ") + has + " may not do this; it needs the " +
                           std::string(to_string(role)) + " role");
      return nullptr;
    }
    return t;
  }

  static std::string state_of(const Review& r) {
    if (!r.verdict) return "waiting";
    return r.verdict->edited ? "edited" : r.verdict->approve ? "approved" : "rejected";
  }

  // An expert's changed version of a waiting review, from the body's `code` (any procedure syntax): it must
  // parse, validate against the cell at detection and apply; then it is approved in place of the candidate.
  void edit(const http::Request& req, http::Response& res) {
    const Token* who = allowed(req, res, Role::expert);
    if (!who) return;
    const auto body = Json::parse(req.body, nullptr, false);
    if (body.is_discarded() || !body.is_object() || !body.contains("code") || !body["code"].is_string() ||
        body["code"].get<std::string>().empty() || (body.contains("reason") && !body["reason"].is_string()))
      return refuse(res, 400, "the body must be a JSON object with a non-empty text 'code' and an optional text 'reason'",
                    "send {\"code\": \"def recovery(): ...\"}, the reviewed code with your changes");
    const std::string code = body["code"];
    const std::string reason = body.value("reason", "");
    const std::size_t id = whole_number(req.matches[1].str()).value_or(0);
    model::Contingency contingency;
    double before = 0;
    std::optional<model::Cell> at_cell;
    std::optional<model::ExecutionState> at_state;
    {
      std::lock_guard lock(m);
      if (id == 0 || id > reviews.size())
        return refuse(res, 404, "there is no review " + (id ? std::to_string(id) : "of that number"),
                      "GET /api/reviews lists them");
      const Review& r = reviews[id - 1];
      if (r.verdict) return refuse(res, 409, "review " + std::to_string(id) + " was already decided by " + r.verdict->reviewer);
      contingency = r.contingency;
      before = r.makespan_before;
      at_cell = detected_cell;
      at_state = detected_state;
    }
    auto parsed = procedure::parse(code, procedure::detect_syntax(code), {"edit"});
    if (!parsed) return refuse(res, 400, parsed.error().str(), "correct the code at the place named");
    if (parsed->size() != 1)
      return refuse(res, 400, "the edit holds " + std::to_string(parsed->size()) + " procedures; send exactly one");
    procedure::Procedure edited = std::move(parsed->front());
    // The code form carries the contingency in its header lines; an edit without them keeps the review's.
    if (edited.contingency.name.empty()) edited.contingency = contingency;
    const auto found = procedure::validate(edited, *at_cell, &*at_state, options.run.recover.validate);
    if (found.has_errors())
      return reply(res, 422, {{"error", "the edit does not validate against the cell; nothing was approved"},
                              {"fix", "correct the findings and send it again"},
                              {"diagnostics", report::diagnostics(found)}});
    Preview effect = preview(*at_cell, *at_state, before, contingency, edited);
    if (!effect.makespan_after)
      return refuse(res, 422, "the edit cannot be applied now: " + effect.problem, "change it so that it applies");
    std::lock_guard lock(m);
    Review& r = reviews[id - 1];
    if (r.verdict) return refuse(res, 409, "review " + std::to_string(id) + " was already decided by " + r.verdict->reviewer);
    r.edited_code = procedure::print_code({edited});
    r.edited_preview = std::move(effect);
    r.verdict = execute::Verdict{true, who->name, reason.empty() ? "edited and approved in the console" : reason, 0,
                                 std::move(edited)};
    changed.notify_all();
    Json out{{"id", id}, {"state", "edited"}, {"reviewer", who->name}, {"code", r.edited_code},
             {"makespan_before", before}};
    out.update(preview_json(r.edited_preview));
    reply(res, 200, out);
  }

  Json status_json() {
    return {{"phase", phase}, {"now", now}, {"tasks_done", done}, {"tasks_total", total},
            {"plan_makespan", makespan ? Json(*makespan) : Json()}, {"events", events.size()},
            {"reviews_waiting", std::count_if(reviews.begin(), reviews.end(), [](const Review& r) { return !r.verdict; })},
            {"outcome", outcome}, {"scenario", scenario.name}, {"speed", options.speed},
            {"instruction_wanted", instruction_wanted}};
  }

  void routes() {
    if (!options.web.empty()) server.mount(options.web);
    // What the server refuses on its own (a limit, a malformed request, no such route) gets a JSON error too.
    server.on_refusal([](http::Response& res, int status, const std::string& message) {
      refuse(res, status, message, status == 404 ? "docs/openapi.yaml lists the routes" : "");
    });
    // The token is checked from the head, before any body is read: without one only the page is served.
    server.check_head([this](const http::Request& req) -> std::optional<http::Response> {
      http::Response res;
      if (!req.path.starts_with("/api/") || allowed(req, res, Role::viewer)) return std::nullopt;
      return res;
    });
    server.Get("/api/status", [this](const http::Request& req, http::Response& res) {
      if (!allowed(req, res, Role::viewer)) return;
      std::lock_guard lock(m);
      reply(res, 200, status_json());
    });
    server.Get("/api/cell", [this](const http::Request& req, http::Response& res) {
      if (!allowed(req, res, Role::viewer)) return;
      std::lock_guard lock(m);
      const model::Cell& c = plan ? plan->cell : cell;
      Json agents = Json::array();
      for (const auto& a : c.agents) agents.push_back({{"id", a.name}, {"kind", model::to_string(a.kind)}});
      reply(res, 200, {{"name", c.name}, {"agents", agents}, {"tree", node_json(c, c.root, status)}});
    });
    server.Get("/api/schedule", [this](const http::Request& req, http::Response& res) {
      if (!allowed(req, res, Role::viewer)) return;
      std::lock_guard lock(m);
      if (!plan) return refuse(res, 404, "there is no plan yet", "start the run: POST /api/run/start");
      reply(res, 200, io::schedule_document(plan->cell, plan->schedule));
    });
    server.Get("/api/gantt.svg", [this](const http::Request& req, http::Response& res) {
      if (!allowed(req, res, Role::viewer)) return;
      std::lock_guard lock(m);
      if (!plan) return refuse(res, 404, "there is no plan yet", "start the run: POST /api/run/start");
      model::ExecutionState state = plan->state;
      state.now = now;
      res.set_content(viz::gantt_svg(plan->cell, plan->schedule, {.title = "plan in force", .state = &state}),
                      "image/svg+xml");
    });
    server.Get("/api/events", [this](const http::Request& req, http::Response& res) {
      if (!allowed(req, res, Role::viewer)) return;
      std::size_t since = 0;
      if (req.has_param("since")) {
        const auto given = whole_number(req.get_param_value("since"));
        if (!given) return refuse(res, 400, "'since' must be a whole number", "give the last sequence number seen, e.g. since=12");
        since = *given;
      }
      std::lock_guard lock(m);
      Json list = Json::array();
      for (std::size_t i = std::min(since, events.size()); i < events.size(); ++i) list.push_back(events[i]);
      reply(res, 200, {{"events", list}});
    });
    // Server-sent events: every trace event as it happens, and the status after it; the status alone at least
    // every heartbeat. Written by the server's loop, so an open stream holds no thread.
    server.Get("/api/stream", [this](const http::Request& req, http::Response& res) {
      if (!allowed(req, res, Role::viewer)) return;
      const auto heartbeat = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options.heartbeat_s));
      res.stream = [this, heartbeat, sent = std::size_t{0},
                    last = std::optional<Clock::time_point>()]() mutable -> std::optional<std::string> {
        std::lock_guard lock(m);
        if (stopping) return std::nullopt;
        const auto at = Clock::now();
        if (last && sent == events.size() && at - *last < heartbeat) return std::string();
        std::string out;
        for (; sent < events.size(); ++sent) out += "event: trace\ndata: " + text_of(events[sent]) + "\n\n";
        out += "event: status\ndata: " + text_of(status_json()) + "\n\n";
        last = at;
        return out;
      };
    });
    // The contingencies so far, from the trace: when each was detected, the procedures, the re-plan.
    server.Get("/api/contingencies", [this](const http::Request& req, http::Response& res) {
      if (!allowed(req, res, Role::viewer)) return;
      std::lock_guard lock(m);
      Json list = Json::array();
      Json plan_before;
      bool open = false;
      for (const auto& e : events) {
        const std::string kind = e.at("event");
        if (kind == "contingency") {
          if (!open) list.push_back({{"detected", e.at("t")}, {"contingencies", Json::array()}, {"procedures", Json::array()},
                                     {"plan_before", plan_before}, {"plan_after", nullptr}});
          open = true;
          list.back()["contingencies"].push_back({{"task", e.value("task", "")}, {"agent", e.value("agent", "")},
                                                  {"what", e.value("detail", "")}});
        } else if (kind == "procedure" && open) {
          list.back()["procedures"].push_back(e.value("detail", ""));
        } else if (kind == "replan") {
          if (open) list.back()["plan_after"] = e.value("makespan", Json());
          open = false;
          plan_before = e.value("makespan", Json());
        }
      }
      reply(res, 200, {{"contingencies", list}});
    });
    server.Get("/api/reviews", [this](const http::Request& req, http::Response& res) {
      if (!allowed(req, res, Role::viewer)) return;
      std::lock_guard lock(m);
      Json list = Json::array();
      for (const auto& r : reviews) {
        Json j{{"id", r.id}, {"contingency", r.contingency.name}, {"code", r.code}, {"score", r.score},
               {"notes", r.notes}, {"implausible", r.implausible}, {"state", state_of(r)},
               {"makespan_before", r.makespan_before}};
        j.update(preview_json(r.preview));
        if (r.verdict) j["reviewer"] = r.verdict->reviewer, j["reason"] = r.verdict->reason;
        if (!r.edited_code.empty()) j["edited"] = Json{{"code", r.edited_code}}, j["edited"].update(preview_json(r.edited_preview));
        list.push_back(std::move(j));
      }
      reply(res, 200, {{"reviews", list}});
    });
    server.Post(R"(/api/reviews/(\d+)/(approve|reject))", [this](const http::Request& req, http::Response& res) {
      const Token* who = allowed(req, res, Role::expert);
      if (!who) return;
      std::string reason;
      if (!req.body.empty()) {
        const auto body = Json::parse(req.body, nullptr, false);
        if (body.is_discarded() || !body.is_object() || (body.contains("reason") && !body["reason"].is_string()))
          return refuse(res, 400, "the body must be a JSON object, with an optional text 'reason'",
                        "send {\"reason\": \"...\"} or nothing");
        reason = body.value("reason", "");
      }
      const bool approve = req.matches[2] == "approve";
      std::lock_guard lock(m);
      const std::size_t id = whole_number(req.matches[1].str()).value_or(0);
      if (id == 0 || id > reviews.size())
        return refuse(res, 404, "there is no review " + (id ? std::to_string(id) : "of that number"),
                      "GET /api/reviews lists them");
      Review& r = reviews[id - 1];
      if (r.verdict) return refuse(res, 409, "review " + std::to_string(id) + " was already decided by " + r.verdict->reviewer);
      r.verdict = execute::Verdict{approve, who->name,
                                   reason.empty() ? (approve ? "approved in the console" : "rejected in the console") : reason, 0};
      changed.notify_all();
      reply(res, 200, {{"id", id}, {"state", approve ? "approved" : "rejected"}, {"reviewer", who->name}});
    });
    server.Post(R"(/api/reviews/(\d+)/edit)",
                [this](const http::Request& req, http::Response& res) { edit(req, res); });
    // The expert's instruction, when the console asks for one (status: instruction_wanted).
    server.Post("/api/instruction", [this](const http::Request& req, http::Response& res) {
      if (!allowed(req, res, Role::expert)) return;
      const auto body = Json::parse(req.body, nullptr, false);
      if (body.is_discarded() || !body.is_object() || !body.contains("text") || !body["text"].is_string() ||
          body["text"].get<std::string>().empty())
        return refuse(res, 400, "the body must be a JSON object with a non-empty text 'text'",
                      "send {\"text\": \"arm_J1 waits for the reset (20 s). Then ...\"}");
      std::lock_guard lock(m);
      if (instruction_wanted.empty() || instruction)
        return refuse(res, 409, "no instruction is asked for now", "write one when the status says instruction_wanted");
      instruction = body["text"].get<std::string>();
      changed.notify_all();
      reply(res, 202, {{"accepted", true}});
    });
    server.Post(R"(/api/run/(start|pause|resume|stop))", [this](const http::Request& req, http::Response& res) {
      if (!allowed(req, res, Role::operator_)) return;
      const std::string what = req.matches[1];
      std::lock_guard lock(m);
      if (what == "start") {
        if (phase != "idle") return refuse(res, 409, "the run was already started (" + phase + ")");
        phase = "running";
        runner = std::thread([this] { run(); });
      } else if (what == "pause" || what == "resume") {
        if (phase == "idle" || phase == "finished" || phase == "stopped")
          return refuse(res, 409, "the run is not going (" + phase + ")");
        paused = what == "pause";
      } else {
        stopping = true;
      }
      changed.notify_all();
      reply(res, 200, status_json());
    });
    // An event reported from outside, in the scenario's event form (docs/run.md); it takes effect at once.
    server.Post("/api/events", [this](const http::Request& req, http::Response& res) {
      if (!allowed(req, res, Role::operator_)) return;
      auto doc = io::parse_document(req.body, io::Syntax::json, "request");
      if (!doc) return refuse(res, 400, doc.error().str(), "send one event object as JSON");
      model::Value wrapper = model::map_value();
      model::Value list = model::sequence_value();
      if (doc->is_map() && !doc->has("at")) model::put(*doc, "at", model::scalar_value("0", false));
      list.items.push_back(std::move(*doc));
      model::put(wrapper, "events", std::move(list));
      std::lock_guard lock(m);
      auto read = io::scenario_from_document(wrapper, plan ? plan->cell : cell, "request");
      if (!read) return refuse(res, 400, read.error().str(), "see docs/run.md for the event form");
      if (phase == "idle" || phase == "finished" || phase == "stopped")
        return refuse(res, 409, "the run is not going (" + phase + ")", "start it first");
      injected.push_back(read->events.front());
      changed.notify_all();
      reply(res, 202, {{"accepted", true}, {"at", now}});
    });
    server.Get("/api/repository", [this](const http::Request& req, http::Response& res) {
      if (!allowed(req, res, Role::viewer)) return;
      model::Contingency query{.name = req.get_param_value("q"), .description = req.get_param_value("q")};
      std::lock_guard lock(m);
      auto found = repo.search({query, cell.name, repository::signals(query, cell), 10});
      if (!found) return refuse(res, 500, found.error().str());
      Json list = Json::array();
      for (const auto& match : *found)
        list.push_back({{"id", match.entry.id}, {"name", match.entry.procedure.name}, {"cell", match.entry.cell},
                        {"contingency", match.entry.procedure.contingency.name}, {"score", match.score},
                        {"code", match.entry.code}});
      reply(res, 200, {{"entries", list}});
    });
  }
};

Console::Console(model::Cell cell, model::Scenario scenario, repository::Repository& repo,
                 const generate::Generator& generator, const generate::Generator& instruction_reader,
                 ConsoleOptions options)
    : state_(std::make_unique<State>(std::move(cell), std::move(scenario), repo, generator, instruction_reader,
                                     std::move(options))) {}

Console::~Console() { stop(); }

std::expected<int, model::Error> Console::start() {
  State& s = *state_;
  s.routes();
  const auto port = s.server.listen(s.options.host, s.options.port);
  if (!port)
    return std::unexpected(model::Error{"cannot listen on " + s.options.host + ":" + std::to_string(s.options.port) +
                                            " (in use, or not an address of this machine)",
                                        {}, model::ErrorKind::unreadable});
  s.server.start();
  return *port;
}

void Console::wait(const std::atomic<bool>* interrupted) {
  State& s = *state_;
  std::unique_lock lock(s.m);
  while (!s.stopping && !(interrupted && interrupted->load()))
    s.changed.wait_for(lock, std::chrono::milliseconds(200));
}

void Console::stop() {
  State& s = *state_;
  {
    std::lock_guard lock(s.m);
    s.stopping = true;
    s.changed.notify_all();
  }
  s.server.stop();
  if (s.runner.joinable()) s.runner.join();
}

}  // namespace mend::serve
