#pragma once
// The cell console (docs/console.md): an HTTP server over one run session (session.hpp), with a JSON API and
// the static page in web/. The routes check the caller's role (access.hpp), call the session and answer in
// JSON. Bound to 127.0.0.1 unless told otherwise.
#include <mend/repository/repository.hpp>
#include <mend/serve/access.hpp>
#include <mend/serve/http_server.hpp>
#include <mend/serve/session.hpp>

#include <atomic>
#include <expected>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace mend::serve {

struct ConsoleOptions {
  std::string host = "127.0.0.1";
  int port = 8080;  // 0: any free port (start() returns it)
  double speed = 10;  // cell seconds per wall second
  std::vector<Token> tokens;
  std::filesystem::path web;  // the folder of the page (index.html)
  // What a client may take of the server: head and body sizes, the time for a request to arrive, the
  // connections in all and per address, the workers (docs/console.md, "Limits").
  http::Limits limits;
  // An event stream with nothing new sends the status at least this often.
  double heartbeat_s = 15;
};

class Console {
 public:
  // The run (started or resumed, reviewed by a person) on `repo`, which must outlive the console.
  Console(usecase::RunSession run, repository::Repository& repo, ConsoleOptions options);
  ~Console();
  Console(const Console&) = delete;
  Console& operator=(const Console&) = delete;

  // Binds and serves in the background; returns the port. The run starts when an operator asks (or when
  // the front end starts the session, to resume a logged run).
  std::expected<int, model::Error> start();
  Session& session();
  // The routes the server answers (method and path pattern), once started: what docs/openapi.yaml describes.
  [[nodiscard]] std::vector<http::Server::RouteName> routes() const;
  // Blocks until an operator stops the console (POST /api/run/stop) or `interrupted` becomes true.
  void wait(const std::atomic<bool>* interrupted = nullptr);
  void stop();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace mend::serve
