#pragma once
// The console's HTTP/1.1 server (docs/console.md, "Limits"), built so that no client can exhaust it. One
// event loop (epoll) reads every connection without blocking and checks a request's head against the limits
// while it arrives; a hook refuses a head (e.g. one without a valid token) before its body is read; a body,
// chunked or not, is kept only up to a limit; a request must arrive whole within a deadline; connections are
// limited per client address and in all. Complete requests run on a small pool of workers, and event streams
// are written by the loop itself, so that no client holds a thread while it waits.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <expected>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <regex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace mend::serve::http {

struct Request {
  std::string method;
  std::string path;  // percent-decoded, without the query
  std::vector<std::pair<std::string, std::string>> headers;  // names in lower case, in the order sent
  std::multimap<std::string, std::string> params;             // the query, decoded
  std::string body;
  std::smatch matches;  // of the route's pattern against `path`

  // The first value of a header (any case of `name`), or "".
  [[nodiscard]] std::string get_header_value(std::string_view name) const;
  [[nodiscard]] bool has_param(const std::string& name) const { return params.contains(name); }
  [[nodiscard]] std::string get_param_value(const std::string& name) const;
};

// What an event stream sends next, called by the loop about every 50 ms: the bytes to send now ("" for none),
// or nothing once the stream is over.
using StreamSource = std::function<std::optional<std::string>()>;

struct Response {
  int status = 200;
  std::vector<std::pair<std::string, std::string>> headers;
  std::string body;
  std::string content_type = "text/plain";
  StreamSource stream;  // set: the answer is an event stream (text/event-stream), written by the loop

  void set_header(std::string name, std::string value) { headers.emplace_back(std::move(name), std::move(value)); }
  void set_content(std::string text, std::string type) {
    body = std::move(text);
    content_type = std::move(type);
  }
};

using Handler = std::function<void(const Request&, Response&)>;
// Fills the body of a refusal the server makes on its own (a limit, a malformed request, no such route).
using Refusal = std::function<void(Response&, int status, const std::string& message)>;
// Looks at a request's head before its body is read: an answer given here is sent at once and the body is
// never read (the connection is closed after it when one was announced).
using HeadCheck = std::function<std::optional<Response>(const Request&)>;

struct Limits {
  std::size_t request_line = 8 * 1024;   // bytes of METHOD TARGET VERSION
  std::size_t head = 16 * 1024;          // bytes of the request line and the header lines together
  std::size_t header_lines = 64;
  std::size_t body = 64 * 1024;          // bytes, chunked or not
  double request_s = 5;                  // for the whole request to arrive, and for an idle connection
  std::size_t connections = 1000;        // in all
  std::size_t per_address = 500;         // from one client address
  std::size_t workers = 4;               // threads that run the handlers
  std::size_t queued = 256;              // complete requests waiting for a worker; past it: 503
  std::size_t streams = 256;             // event streams open at once; past it: 503
  std::size_t stream_backlog = 1 << 20;  // bytes unsent to a stream client before it is dropped
};

class Server {
 public:
  explicit Server(Limits limits = {});
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  // Routes: `pattern` must match the whole path (a std::regex; its groups land in Request::matches).
  void Get(const std::string& pattern, Handler handler);
  void Post(const std::string& pattern, Handler handler);
  // The routes registered, in order: each method with its pattern as written, so that a description of the
  // API can be checked against what the server answers.
  struct RouteName {
    std::string method;
    std::string pattern;
  };
  [[nodiscard]] std::vector<RouteName> routes() const;
  // Files of `folder` answer GET requests no route takes ("/" is index.html).
  void mount(std::filesystem::path folder) { files_ = std::move(folder); }
  void on_refusal(Refusal refusal) { refusal_ = std::move(refusal); }
  void check_head(HeadCheck check) { head_check_ = std::move(check); }

  // Binds (port 0: any free one) and returns the port, or why it cannot.
  std::expected<int, std::string> listen(const std::string& host, int port);
  // Serves in background threads until stop().
  void start();
  void stop();

 private:
  struct Connection;
  struct Route {
    std::string method;
    std::string text;
    std::regex pattern;
    Handler handler;
  };
  struct Job {
    std::uint64_t connection;
    Request request;
  };
  struct Done {
    std::uint64_t connection;
    Response response;
  };

  void loop();
  void work();
  void accept_all();
  void on_readable(Connection& c);
  void on_writable(Connection& c);
  void advance(Connection& c);  // parses what was read and moves the connection on
  void read_body(Connection& c);
  void refuse(Connection& c, int status, const std::string& message);
  void answer(Connection& c, Response response);
  void begin_request(Connection& c);
  void finish_output(Connection& c);
  void feed(Connection& c);
  void feed_streams();
  void expire(std::chrono::steady_clock::time_point now);
  void close(Connection& c);
  void watch(Connection& c);  // the epoll interest for what the connection waits for
  bool make_room(const std::string& address);
  Response dispatch(Request& request) const;

  Limits limits_;
  std::vector<Route> routes_;
  std::filesystem::path files_;
  Refusal refusal_;
  HeadCheck head_check_;

  int listener_ = -1, epoll_ = -1, wake_ = -1;
  std::atomic<bool> stopping_{false};
  std::thread loop_thread_;
  std::vector<std::thread> workers_;

  // The loop's own state.
  std::map<std::uint64_t, std::unique_ptr<Connection>> connections_;
  std::size_t streams_ = 0;
  std::map<std::string, std::size_t> per_address_;
  std::uint64_t next_id_ = 1;

  // Shared with the workers.
  std::mutex m_;
  std::condition_variable work_ready_;
  std::deque<Job> jobs_;
  std::deque<Done> done_;
};

}  // namespace mend::serve::http
