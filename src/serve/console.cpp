// The console's routes: each turns a request into a call of the session (session.hpp) and its answer into
// JSON; who may call what is checked here (access.hpp).
#include <mend/execute/trace.hpp>
#include <mend/io/schedule_io.hpp>
#include <mend/report/json.hpp>
#include <mend/report/proposal.hpp>
#include <mend/report/repository.hpp>
#include <mend/serve/console.hpp>
#include <mend/serve/http_server.hpp>
#include <mend/viz/gantt.hpp>

#include <nlohmann/json.hpp>

#include <charconv>
#include <chrono>
#include <initializer_list>
#include <optional>

namespace mend::serve {
namespace {

using Json = nlohmann::ordered_json;
using Clock = std::chrono::steady_clock;

// JSON text of an answer. Refusals may quote what the client sent, which need not be UTF-8: such bytes
// become U+FFFD rather than an exception.
std::string text_of(const Json& body) { return body.dump(-1, ' ', false, Json::error_handler_t::replace); }

void reply(http::Response& res, int status, const Json& body) {
  res.status = status;
  res.set_content(text_of(body), "application/json");
}

// The failure's kind, a stable key beside the HTTP status.
std::string_view failure_kind(int status) {
  switch (status) {
    case 400: return "bad-request";
    case 401: return "unauthorized";
    case 403: return "forbidden";
    case 404: return "not-found";
    case 408: return "timeout";
    case 409: return "conflict";
    case 413: case 414: case 431: return "too-large";
    case 422: return "invalid";
    case 501: return "not-implemented";
    case 503: return "unavailable";
    default: return status >= 500 ? "internal" : "bad-request";
  }
}

// report's one error body, as the command line's --json gives it.
void refuse(http::Response& res, int status, const std::string& message, const std::string& fix = {},
            model::Diagnostics details = {}) {
  reply(res, status, report::failure({std::string(failure_kind(status)), message, {}, fix, std::move(details)}));
}

// A whole number written in decimal digits only, within range; nothing else.
std::optional<std::size_t> whole_number(std::string_view text) {
  std::size_t n = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), n);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return n;
}

Json optional_number(const std::optional<double>& x) { return x ? Json(*x) : Json(); }

Json event_json(const execute::TraceEvent& e, std::size_t seq) {
  Json j = Json::parse(execute::trace_line(e));
  j["seq"] = seq;
  return j;
}

Json status_json(const Status& s) {
  return {{"phase", to_string(s.phase)}, {"now", s.now}, {"tasks_done", s.done}, {"tasks_total", s.total},
          {"plan_makespan", optional_number(s.makespan)}, {"events", s.events}, {"reviews_waiting", s.reviews_waiting},
          {"outcome", s.outcome}, {"scenario", s.scenario}, {"speed", s.speed},
          {"instruction_wanted", s.instruction_wanted}, {"run", s.run ? Json(*s.run) : Json()}};
}

// A review: {id, contingency, state, reviewer?, reason?}, the proposal's fields (report::proposal), and the
// expert's changed version as a proposal of its own (`edited`).
Json review_json(const Review& r) {
  Json j{{"id", r.id}, {"contingency", report::contingency(r.contingency)}, {"state", to_string(r.state())}};
  if (r.verdict) j["reviewer"] = r.verdict->reviewer, j["reason"] = r.verdict->reason;
  j.update(report::proposal(usecase::proposal_view(r.candidate, r.preview)));
  if (r.edited) j["edited"] = report::proposal(usecase::proposal_view(*r.edited, r.edited_preview));
  return j;
}

int http_status(Refusal::Kind kind) {
  switch (kind) {
    case Refusal::Kind::malformed: return 400;
    case Refusal::Kind::not_found: return 404;
    case Refusal::Kind::conflict: return 409;
    case Refusal::Kind::invalid: return 422;
  }
  return 400;
}

void refuse(http::Response& res, const Refusal& r) { refuse(res, http_status(r.kind), r.message, r.fix, r.diagnostics); }

// The body of a POST: a JSON object whose `required` fields (if any) are non-empty texts and whose
// `optional` ones, when present, are texts; nothing when it is not.
std::optional<Json> text_fields(const std::string& text, std::initializer_list<const char*> required,
                                std::initializer_list<const char*> optional) {
  const auto body = Json::parse(text, nullptr, false);
  if (body.is_discarded() || !body.is_object()) return std::nullopt;
  for (const char* name : required)
    if (!body.contains(name) || !body[name].is_string() || body[name].get<std::string>().empty()) return std::nullopt;
  for (const char* name : optional)
    if (body.contains(name) && !body[name].is_string()) return std::nullopt;
  return body;
}

}  // namespace

struct Console::State {
  ConsoleOptions options;
  Session session;
  http::Server server;

  State(usecase::RunSession run, repository::Repository& repo, ConsoleOptions o)
      : options(std::move(o)), session(std::move(run), repo, {.speed = options.speed}), server(options.limits) {}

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

  // The review number of a route's path, 0 when it is none.
  static std::size_t review_id(const http::Request& req) { return whole_number(req.matches[1].str()).value_or(0); }

  template <class T, class F>
  static void answer(http::Response& res, const Answer<T>& a, int status, F&& to_json) {
    if (!a) return refuse(res, a.error());
    reply(res, status, to_json(*a));
  }

  void reading_routes() {
    server.Get("/api/status", [this](const http::Request& req, http::Response& res) {
      if (allowed(req, res, Role::viewer)) reply(res, 200, status_json(session.status()));
    });
    // Who the caller is, so that the page offers only what the role may do.
    server.Get("/api/me", [this](const http::Request& req, http::Response& res) {
      if (const Token* t = allowed(req, res, Role::viewer))
        reply(res, 200, {{"name", t->name}, {"role", to_string(t->role)}});
    });
    server.Get("/api/cell", [this](const http::Request& req, http::Response& res) {
      if (!allowed(req, res, Role::viewer)) return;
      const CellView view = session.cell();
      reply(res, 200, report::cell(view.cell, {.state = &view.state, .roles = &view.roles}));
    });
    server.Get("/api/schedule", [this](const http::Request& req, http::Response& res) {
      if (!allowed(req, res, Role::viewer)) return;
      const auto plan = session.plan();
      if (!plan) return refuse(res, 404, "there is no plan yet", "start the run: POST /api/run/start");
      reply(res, 200, io::schedule_document(plan->cell, plan->schedule));
    });
    server.Get("/api/gantt.svg", [this](const http::Request& req, http::Response& res) {
      if (!allowed(req, res, Role::viewer)) return;
      const auto plan = session.plan();
      if (!plan) return refuse(res, 404, "there is no plan yet", "start the run: POST /api/run/start");
      res.set_content(viz::gantt_svg(plan->cell, plan->schedule, {.title = "plan in force", .state = &plan->state}),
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
      Json list = Json::array();
      std::size_t seq = since;
      for (const auto& e : session.events(since)) list.push_back(event_json(e, ++seq));
      reply(res, 200, {{"events", list}});
    });
    // Server-sent events: every trace event as it happens, and the status after it; the status alone at least
    // every heartbeat. Written by the server's loop, so an open stream holds no thread. A client that
    // reconnects says where it was (?since=N, or the Last-Event-ID header): it gets what it missed.
    server.Get("/api/stream", [this](const http::Request& req, http::Response& res) {
      if (!allowed(req, res, Role::viewer)) return;
      std::size_t since = 0;
      const std::string last = req.has_param("since") ? req.get_param_value("since") : req.get_header_value("Last-Event-ID");
      if (!last.empty()) {
        const auto given = whole_number(last);
        if (!given) return refuse(res, 400, "'since' must be a whole number", "give the last sequence number seen, e.g. since=12");
        since = *given;
      }
      const auto heartbeat = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options.heartbeat_s));
      res.stream = [this, heartbeat, sent = since,
                    last = std::optional<Clock::time_point>()]() mutable -> std::optional<std::string> {
        if (session.stopping()) return std::nullopt;
        const auto at = Clock::now();
        const auto news = session.events(sent);
        if (last && news.empty() && at - *last < heartbeat) return std::string();
        std::string out;
        for (const auto& e : news) {
          ++sent;
          out += "id: " + std::to_string(sent) + "\nevent: trace\ndata: " + text_of(event_json(e, sent)) + "\n\n";
        }
        out += "event: status\ndata: " + text_of(status_json(session.status())) + "\n\n";
        last = at;
        return out;
      };
    });
    // The contingencies so far, from the trace: when each was detected, the procedures, the re-plan.
    server.Get("/api/contingencies", [this](const http::Request& req, http::Response& res) {
      if (!allowed(req, res, Role::viewer)) return;
      Json list = Json::array();
      for (const auto& h : session.handlings()) {
        Json detected = Json::array();
        for (const auto& c : h.contingencies) detected.push_back({{"task", c.task}, {"agent", c.agent}, {"what", c.what}});
        list.push_back({{"detected", h.detected}, {"contingencies", detected}, {"procedures", h.procedures},
                        {"plan_before", optional_number(h.plan_before)}, {"plan_after", optional_number(h.plan_after)}});
      }
      reply(res, 200, {{"contingencies", list}});
    });
    server.Get("/api/reviews", [this](const http::Request& req, http::Response& res) {
      if (!allowed(req, res, Role::viewer)) return;
      Json list = Json::array();
      for (const auto& r : session.reviews()) list.push_back(review_json(r));
      reply(res, 200, {{"reviews", list}});
    });
    server.Get("/api/repository", [this](const http::Request& req, http::Response& res) {
      if (!allowed(req, res, Role::viewer)) return;
      auto found = session.search(req.get_param_value("q"));
      if (!found) return reply(res, 500, report::failure("the repository", found.error()));
      Json list = Json::array();
      for (const auto& match : *found) list.push_back(report::match(list.size() + 1, match));
      reply(res, 200, {{"matches", list}});
    });
  }

  void expert_routes() {
    server.Post(R"(/api/reviews/(\d+)/(approve|reject))", [this](const http::Request& req, http::Response& res) {
      const Token* who = allowed(req, res, Role::expert);
      if (!who) return;
      const auto body = req.body.empty() ? std::optional<Json>(Json::object()) : text_fields(req.body, {}, {"reason"});
      if (!body)
        return refuse(res, 400, "the body must be a JSON object, with an optional text 'reason'",
                      "send {\"reason\": \"...\"} or nothing");
      const bool approve = req.matches[2] == "approve";
      answer(res, session.decide(review_id(req), approve, who->name, body->value("reason", "")), 200, review_json);
    });
    // An expert's changed version of a waiting review, from the body's `code` (any procedure syntax), checked
    // at the moment of detection; then it is approved in place of the candidate.
    server.Post(R"(/api/reviews/(\d+)/edit)", [this](const http::Request& req, http::Response& res) {
      const Token* who = allowed(req, res, Role::expert);
      if (!who) return;
      const auto body = text_fields(req.body, {"code"}, {"reason"});
      if (!body)
        return refuse(res, 400, "the body must be a JSON object with a non-empty text 'code' and an optional text 'reason'",
                      "send {\"code\": \"def recovery(): ...\"}, the reviewed code with your changes");
      answer(res, session.edit(review_id(req), (*body)["code"], who->name, body->value("reason", "")), 200, review_json);
    });
    // The expert's instruction, when the console asks for one (status: instruction_wanted).
    server.Post("/api/instruction", [this](const http::Request& req, http::Response& res) {
      if (!allowed(req, res, Role::expert)) return;
      const auto body = text_fields(req.body, {"text"}, {});
      if (!body)
        return refuse(res, 400, "the body must be a JSON object with a non-empty text 'text'",
                      "send {\"text\": \"arm_J1 waits for the reset (20 s). Then ...\"}");
      const auto given = session.instruct((*body)["text"]);
      if (!given) return refuse(res, given.error());
      reply(res, 202, {{"accepted", true}});
    });
  }

  void operator_routes() {
    server.Post(R"(/api/run/(start|pause|resume|stop))", [this](const http::Request& req, http::Response& res) {
      if (!allowed(req, res, Role::operator_)) return;
      const std::string what = req.matches[1];
      const auto done = what == "start"  ? session.start()
                        : what == "stop" ? Answer<Status>(session.stop())
                                         : session.pause(what == "pause");
      answer(res, done, 200, status_json);
    });
    // An event reported from outside, in the scenario's event form (docs/run.md); it takes effect at once.
    server.Post("/api/events", [this](const http::Request& req, http::Response& res) {
      if (!allowed(req, res, Role::operator_)) return;
      answer(res, session.report(req.body), 202, [](double at) -> Json { return {{"accepted", true}, {"at", at}}; });
    });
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
    reading_routes();
    expert_routes();
    operator_routes();
  }
};

Console::Console(usecase::RunSession run, repository::Repository& repo, ConsoleOptions options)
    : state_(std::make_unique<State>(std::move(run), repo, std::move(options))) {}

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

Session& Console::session() { return state_->session; }

std::vector<http::Server::RouteName> Console::routes() const { return state_->server.routes(); }

void Console::wait(const std::atomic<bool>* interrupted) { state_->session.wait(interrupted); }

void Console::stop() {
  state_->session.stop();
  state_->server.stop();
}

}  // namespace mend::serve
