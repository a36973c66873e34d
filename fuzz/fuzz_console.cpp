// libFuzzer target: the console's HTTP server (serve/console.hpp), over loopback. Each input is sent as raw
// bytes on a fresh connection, as a client would, in pieces where it holds the line "@@pause@@" (so that
// heads, chunk sizes and bodies arrive split, as from a slow or streaming client); the oracle is that no
// answer is a 5xx (but 501 for a transfer coding it does not take) and that the server still answers a
// status request afterwards. One console lives for the whole run, seeded with the ATV
// repository entries, so inputs that start the run, approve, edit or inject events reach a live cell.
#include "fuzz_io.hpp"

#include <mend/generate/case_based.hpp>
#include <mend/generate/instruction.hpp>
#include <mend/io/scenario_io.hpp>
#include <mend/procedure/source.hpp>
#include <mend/repository/repository.hpp>
#include <mend/serve/console.hpp>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <optional>
#include <string>

namespace {

using namespace mend;

// The secrets the seeds use (fuzz/seeds/console/).
constexpr const char* tokens = "viewer vera viewer-secret-0123456789\noperator otto operator-secret-0123456789\n"
                               "expert erin expert-secret-0123456789\n";

struct Served {
  repository::Repository repo;
  generate::CaseBasedGenerator case_based;
  generate::InstructionReader reader;
  std::optional<serve::Console> console;
  int port = 0;

  explicit Served(repository::Repository r) : repo(std::move(r)) {
    const model::Cell& cell = fuzz::atv_cell();
    for (const auto& file : std::filesystem::directory_iterator(MEND_SOURCE_DIR "/examples/repository")) {
      if (!file.path().filename().string().starts_with("atv_")) continue;
      auto procedures = procedure::read_procedures(file.path().string());
      fuzz::require(procedures.has_value(), "an example repository entry does not read");
      for (const auto& p : *procedures) {
        auto id = repo.propose({p, cell.name, repository::Source::human, repository::signals(p.contingency, cell), {}});
        fuzz::require(id && repo.approve(*id, {{"seed set", "", {}}, &cell, {}}).has_value(), "a seed is refused");
      }
    }
    auto scenario = io::read_scenario(MEND_SOURCE_DIR "/examples/scenarios/atv_run/scenario.yaml", cell);
    auto parsed = serve::parse_tokens(tokens, "tokens");
    fuzz::require(scenario && parsed, "the scenario or the tokens do not read");
    serve::ConsoleOptions options{.port = 0, .speed = 5000, .tokens = *parsed,
                                  .limits = {.body = 16 * 1024, .request_s = 0.2}, .heartbeat_s = 0.05};
    options.run.recover.plan.time_limit_s = 0.5;
    console.emplace(cell, *scenario, repo, case_based, reader, options);
    auto started = console->start();
    fuzz::require(started.has_value(), "the console does not start");
    port = *started;
  }
};

Served& served() {
  static Served s(*repository::Repository::open(fuzz::scratch() / "console.db"));
  return s;
}

// Whether `answer` holds a whole response: headers and as many body bytes as Content-Length says. A stream
// (chunked) never ends on its own; its first part is enough.
bool whole(const std::string& answer) {
  const auto end = answer.find("\r\n\r\n");
  if (end == std::string::npos) return false;
  const std::string head = answer.substr(0, end);
  if (head.find("Transfer-Encoding: chunked") != std::string::npos) return true;
  const auto at = head.find("Content-Length: ");
  if (at == std::string::npos) return true;
  return answer.size() - end - 4 >= std::stoul(head.substr(at + 16));
}

// Sends `bytes` on a new connection and gives what came back: the first response, or what came before the
// server closed the connection (it closes an incomplete request after its read timeout), or after 3 s.
std::optional<std::string> exchange(int port, std::string_view bytes) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  fuzz::require(fd >= 0, "no socket");
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
    ::close(fd);
    return std::nullopt;
  }
  constexpr std::string_view pause = "@@pause@@\r\n";
  for (bool open = true; open && !bytes.empty();) {
    const auto at = bytes.find(pause);
    const std::string_view piece = bytes.substr(0, at);
    for (std::size_t sent = 0; sent < piece.size();) {
      const auto n = ::send(fd, piece.data() + sent, piece.size() - sent, MSG_NOSIGNAL);
      if (n <= 0) {
        open = false;  // the server may close early (a refused body); what it said is still read
        break;
      }
      sent += static_cast<std::size_t>(n);
    }
    bytes = at == std::string_view::npos ? std::string_view() : bytes.substr(at + pause.size());
    if (!bytes.empty()) ::poll(nullptr, 0, 20);
  }
  std::string answer;
  char buffer[4096];
  for (int waited_ms = 0; waited_ms < 3000 && !whole(answer);) {
    pollfd ready{fd, POLLIN, 0};
    if (::poll(&ready, 1, 10) == 0) {
      waited_ms += 10;
      continue;
    }
    const auto n = ::recv(fd, buffer, sizeof buffer, 0);
    if (n <= 0) break;
    answer.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(fd);
  return answer;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  Served& s = served();
  const auto answer = exchange(s.port, {reinterpret_cast<const char*>(data), size});
  fuzz::require(answer.has_value(), "the console stopped accepting connections");
  // 501 is the answer RFC 9112 asks for a transfer coding the server does not take; any other 5xx is a fault.
  fuzz::require(answer->compare(0, 10, "HTTP/1.1 5") != 0 || answer->starts_with("HTTP/1.1 501"),
                "the console answered with a 5xx");
  const auto status = exchange(s.port, "GET /api/status HTTP/1.1\r\nHost: x\r\nConnection: close\r\n"
                                       "Authorization: Bearer viewer-secret-0123456789\r\n\r\n");
  fuzz::require(status && status->starts_with("HTTP/1.1 200"), "the console no longer answers a status request");
  return 0;
}
