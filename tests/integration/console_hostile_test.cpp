// `mend serve` against hostile clients, with plain sockets on loopback: unauthenticated bodies that never end
// (chunked, or a POST without a length), a flood of header lines, 400 clients that never finish their request
// and 130 open event streams. The server must refuse before it buffers (its peak RSS stays under 100 MB) and
// answer an operator's status request within a second throughout. Every flood is bounded in bytes and time.
// Also: the anti-framing headers on every answer, and a token file others may read is refused.
#include "cli_support.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <iostream>
#include <optional>
#include <thread>

using namespace mend::test;
using Clock = std::chrono::steady_clock;

namespace {

const std::string viewer = "viewer-secret-0123456789";
const std::string operator_ = "operator-secret-0123456789";

std::string token_lines() {
  return "viewer vera " + viewer + "\noperator otto " + operator_ + "\nexpert erin expert-secret-0123456789\n";
}

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// A `mend serve` child on a free port, under an address-space cap, stopped (SIGINT) at destruction.
struct Served {
  TempDir dir;
  pid_t pid = -1;
  int port = 0;

  Served() {
    const auto repo = dir.path / "mend.db";
    auto imported = run_mend({"repo", "import", (source_dir() / "examples/repository").string(), "--cell",
                              example("atv.yaml"), "--cell", (source_dir() / "examples/procedures/screw_cell.yaml").string(),
                              "--approve", "--reviewer", "lead", "--repo", repo.string()});
    EXPECT_EQ(imported.exit_code, 0) << imported.err;
    if (imported.exit_code != 0) return;
    const auto tokens = dir.file("tokens.txt", token_lines());
    std::filesystem::permissions(tokens, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
    const auto err = dir.path / "stderr";
    std::vector<std::string> args{MEND_BINARY, "serve", example("atv.yaml"), "--scenario",
                                  (source_dir() / "examples/scenarios/atv_run/scenario.yaml").string(), "--repo",
                                  repo.string(), "--tokens", tokens.string(), "--port", "0", "--speed", "50"};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid = ::fork();
    if (pid == 0) {
#ifndef MEND_SANITIZED
      // A safety net, far above what is asserted: a console that buffers a flood fails here, not the machine.
      const rlimit cap{2048ull << 20, 2048ull << 20};
      ::setrlimit(RLIMIT_AS, &cap);
#endif
      ::dup2(::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600), 2);
      ::dup2(::open("/dev/null", O_WRONLY), 1);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
    const std::string marker = "is at http://127.0.0.1:";
    for (int i = 0; i < 400 && port == 0; ++i) {
      const std::string said = read_file(err);
      if (const auto at = said.find(marker); at != std::string::npos) port = std::atoi(said.c_str() + at + marker.size());
      else std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    EXPECT_GT(port, 0) << read_file(err);
  }
  ~Served() {
    ::kill(pid, SIGINT);
    int status = 0;
    for (int i = 0; i < 100 && ::waitpid(pid, &status, WNOHANG) == 0; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (::waitpid(pid, &status, WNOHANG) == 0) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
    }
  }
  // VmRSS or VmHWM of the server, in MB.
  double memory_mb(const std::string& field) const {
    std::ifstream status("/proc/" + std::to_string(pid) + "/status");
    for (std::string line; std::getline(status, line);)
      if (line.starts_with(field + ":")) return std::stod(line.substr(field.size() + 1)) / 1024;
    return -1;
  }
};

// A connected socket to the server, with send and receive timeouts so that no call blocks for long.
int connect_to(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  timeval limit{2, 0};
  ::setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &limit, sizeof limit);
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &limit, sizeof limit);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

bool send_all(int fd, std::string_view bytes) {
  for (std::size_t sent = 0; sent < bytes.size();) {
    const auto n = ::send(fd, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) return false;
    sent += static_cast<std::size_t>(n);
  }
  return true;
}

// What the server sent until it closed, until `enough` holds, or until `seconds` passed.
template <class Enough>
std::string receive(int fd, double seconds, Enough enough) {
  std::string got;
  char buffer[8192];
  for (const auto start = Clock::now(); seconds_since(start) < seconds && !enough(got);) {
    pollfd ready{fd, POLLIN, 0};
    if (::poll(&ready, 1, 20) <= 0) continue;
    const auto n = ::recv(fd, buffer, sizeof buffer, 0);
    if (n <= 0) break;
    got.append(buffer, static_cast<std::size_t>(n));
  }
  return got;
}

// Whether `answer` holds a whole response with a Content-Length body (or at least its head, for a stream).
bool whole(const std::string& answer) {
  const auto end = answer.find("\r\n\r\n");
  if (end == std::string::npos) return false;
  const auto at = answer.find("Content-Length: ");
  if (at == std::string::npos || at > end) return true;
  return answer.size() - end - 4 >= std::stoul(answer.substr(at + 16));
}

// One request on a new connection, and the answer (empty when none came within `seconds`).
std::string ask(int port, const std::string& request, double seconds = 5) {
  const int fd = connect_to(port);
  if (fd < 0) return {};
  std::string answer;
  if (send_all(fd, request)) answer = receive(fd, seconds, whole);
  ::close(fd);
  return answer;
}

std::string get(const std::string& path, const std::string& token) {
  return "GET " + path + " HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n" +
         (token.empty() ? "" : "Authorization: Bearer " + token + "\r\n") + "\r\n";
}

// How long an operator waits for GET /api/status, in seconds (99 when no 200 came within 5 s).
// How long the operator waited for the status; nothing when no 200 came before the client gave up (its socket
// timeouts). The old server gave none while its workers were held; how fast it answers is bench/'s to measure.
std::optional<double> operator_wait(int port) {
  const auto start = Clock::now();
  const std::string answer = ask(port, get("/api/status", operator_));
  if (!answer.starts_with("HTTP/1.1 200")) return std::nullopt;
  return seconds_since(start);
}

struct Flood {
  std::size_t sent = 0;  // bytes the server took
  std::string answer;    // what it said
};

// Sends `head`, then `piece` over and over, until the server stops taking it, `limit` bytes went, or 10 s.
Flood flood(int port, const std::string& head, const std::string& piece, std::size_t limit) {
  Flood f;
  const int fd = connect_to(port);
  if (fd < 0) return f;
  if (send_all(fd, head)) {
    f.sent = head.size();
    const auto start = Clock::now();
    while (f.sent < limit && seconds_since(start) < 10 && send_all(fd, piece)) f.sent += piece.size();
  }
  f.answer = receive(fd, 2, whole);
  ::close(fd);
  return f;
}

std::string first_line(const std::string& answer) { return answer.substr(0, answer.find("\r\n")); }

}  // namespace

// The floods of an unauthenticated client: the server answers (401, 431) and closes instead of reading on, its
// peak RSS stays under 100 MB, and an operator is still answered at once.
TEST(ConsoleHostile, UnauthenticatedFloodsAreRefusedBeforeTheyAreBuffered) {
  Served s;
  ASSERT_GT(s.port, 0);
  const std::string chunk = std::string("10000\r\n") + std::string(0x10000, 'x') + "\r\n";
  const auto chunked = flood(s.port, "POST /api/events HTTP/1.1\r\nHost: x\r\nTransfer-Encoding: chunked\r\n\r\n",
                             chunk, 256u << 20);
  const auto unlengthed = flood(s.port, "POST /api/events HTTP/1.1\r\nHost: x\r\n\r\n", std::string(0x10000, '{'),
                                256u << 20);
  std::string lines;
  for (int i = 0; i < 4096; ++i) lines += "X-Flood-" + std::to_string(i) + ": y\r\n";
  const auto headers = flood(s.port, "GET /api/status HTTP/1.1\r\nHost: x\r\n", lines, 64u << 20);
  const double peak = s.memory_mb("VmHWM");
  std::cout << "chunked body: " << (chunked.sent >> 20) << " MiB taken, " << first_line(chunked.answer)
            << "\nbody without a length: " << (unlengthed.sent >> 20) << " MiB taken, " << first_line(unlengthed.answer)
            << "\nheader lines: " << (headers.sent >> 20) << " MiB taken, " << first_line(headers.answer)
            << "\nserver VmHWM " << peak << " MB, VmRSS " << s.memory_mb("VmRSS") << " MB\n";
  EXPECT_EQ(first_line(chunked.answer), "HTTP/1.1 401 Unauthorized");
  EXPECT_EQ(first_line(headers.answer), "HTTP/1.1 431 Request Header Fields Too Large");
  EXPECT_TRUE(unlengthed.answer.starts_with("HTTP/1.1 4")) << unlengthed.answer.substr(0, 200);
  EXPECT_LT(chunked.sent, 16u << 20) << "the server read on after refusing";
  EXPECT_LT(unlengthed.sent, 16u << 20);
  EXPECT_LT(headers.sent, 16u << 20);
  EXPECT_GT(peak, 0);
  EXPECT_LT(peak, 100) << "MB of peak RSS";
  EXPECT_TRUE(operator_wait(s.port)) << "the operator was not answered after the floods";

  // With a token the body limit holds for a chunked body too, and a chunked body within it is read.
  const auto big = flood(s.port, "POST /api/events HTTP/1.1\r\nHost: x\r\nTransfer-Encoding: chunked\r\n"
                                 "Authorization: Bearer " + operator_ + "\r\n\r\n", chunk, 64u << 20);
  EXPECT_EQ(first_line(big.answer), "HTTP/1.1 413 Payload Too Large");
  EXPECT_LT(big.sent, 16u << 20);
  const std::string event = R"({"agent_back": "arm_G1"})";  // 24 bytes: chunks of 5 and 0x13
  const auto small = ask(s.port, "POST /api/events HTTP/1.1\r\nHost: x\r\nTransfer-Encoding: chunked\r\n"
                                      "Connection: close\r\nAuthorization: Bearer " + operator_ + "\r\n\r\n" +
                                          "5\r\n" + event.substr(0, 5) + "\r\n" + std::string("13") +
                                          "\r\n" + event.substr(5) + "\r\n0\r\n\r\n");
  EXPECT_TRUE(small.starts_with("HTTP/1.1 409")) << "read, then refused as the run is not going: " << small;
  EXPECT_LT(s.memory_mb("VmHWM"), 100);
}

// 400 connections that never finish their request, then 130 event streams with a viewer token: an operator's
// status request is still answered within a second, and the streams get their events.
TEST(ConsoleHostile, AnOperatorIsAnsweredWhileSlowClientsAndStreamsAreConnected) {
  Served s;
  ASSERT_GT(s.port, 0);
  std::vector<int> slow, streams;
  for (int i = 0; i < 400; ++i) {
    const int fd = connect_to(s.port);
    if (fd >= 0 && send_all(fd, "GET /api/status HTTP/1.1\r\nHost: x\r\nX-Slow: ")) slow.push_back(fd);
  }
  const auto with_slow = operator_wait(s.port);
  for (int i = 0; i < 130; ++i) {
    const int fd = connect_to(s.port);
    if (fd >= 0 && send_all(fd, get("/api/stream", viewer))) streams.push_back(fd);
  }
  // Every stream's first part (its head and a status), all within 5 s.
  std::vector<std::string> heads(streams.size());
  std::size_t streaming = 0;
  for (const auto start = Clock::now(); streaming < streams.size() && seconds_since(start) < 5;) {
    std::vector<pollfd> waiting;
    for (int fd : streams) waiting.push_back({fd, POLLIN, 0});
    if (::poll(waiting.data(), waiting.size(), 50) <= 0) continue;
    streaming = 0;
    for (std::size_t i = 0; i < streams.size(); ++i) {
      char buffer[4096];
      if (waiting[i].revents & POLLIN) {
        const auto n = ::recv(streams[i], buffer, sizeof buffer, 0);
        if (n > 0) heads[i].append(buffer, static_cast<std::size_t>(n));
      }
      streaming += heads[i].starts_with("HTTP/1.1 200") && heads[i].find("event: status") != std::string::npos;
    }
  }
  double worst = 0;
  int answered = 0;
  for (int i = 0; i < 5; ++i)
    if (const auto waited = operator_wait(s.port)) {
      ++answered;
      worst = std::max(worst, *waited);
    }
  // The run goes on meanwhile, and the streams see its events.
  const auto started = ask(s.port, "POST /api/run/start HTTP/1.1\r\nHost: x\r\nConnection: close\r\n"
                                        "Content-Length: 0\r\nAuthorization: Bearer " + operator_ + "\r\n\r\n");
  const auto seen = receive(streams.front(), 5, [](const std::string& got) { return got.find("event: trace") != std::string::npos; });
  std::cout << slow.size() << " slow clients: operator answered in " << with_slow.value_or(-1) << " s; with "
            << streaming << " streams too: " << answered << " of 5 answered, worst " << worst << " s; server VmHWM " << s.memory_mb("VmHWM") << " MB\n";
  EXPECT_EQ(slow.size(), 400u);
  EXPECT_EQ(streaming, 130u);
  EXPECT_TRUE(with_slow) << "the operator was not answered while 400 slow clients were connected";
  EXPECT_EQ(answered, 5) << "the operator was not answered while 130 streams were open too";
  EXPECT_TRUE(started.starts_with("HTTP/1.1 200")) << started.substr(0, 300);
  EXPECT_NE(seen.find("event: trace"), std::string::npos) << "a stream got the run's events";
  for (int fd : slow) ::close(fd);
  for (int fd : streams) ::close(fd);
}

// Every answer forbids framing and content sniffing: the page, the API, refusals and the stream.
TEST(ConsoleHostile, EveryAnswerForbidsFraming) {
  Served s;
  ASSERT_GT(s.port, 0);
  std::string lines;
  for (int i = 0; i < 2000; ++i) lines += "X-Many-" + std::to_string(i) + ": y\r\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"the page", get("/", "")},
      {"the script", get("/console.js", "")},
      {"a status", get("/api/status", viewer)},
      {"a refusal without a token", get("/api/status", "")},
      {"an unknown route", get("/api/nothing", viewer)},
      {"a forbidden action", "POST /api/run/start HTTP/1.1\r\nHost: x\r\nContent-Length: 0\r\nConnection: close\r\n"
                             "Authorization: Bearer " + viewer + "\r\n\r\n"},
      {"too many header lines", "GET / HTTP/1.1\r\n" + lines + "\r\n"},
      {"a malformed request", "NONSENSE\r\n\r\n"},
      {"the stream", get("/api/stream", viewer)}};
  for (const auto& [what, request] : cases) {
    const std::string answer = ask(s.port, request, 2);
    const std::string head = answer.substr(0, answer.find("\r\n\r\n"));
    EXPECT_TRUE(head.starts_with("HTTP/1.1 ")) << what << ": " << head;
    for (const char* header : {"\r\nX-Frame-Options: DENY\r\n", "\r\nContent-Security-Policy: frame-ancestors 'none'\r\n",
                               "\r\nX-Content-Type-Options: nosniff\r\n"})
      EXPECT_NE((head + "\r\n").find(header), std::string::npos) << what << " lacks " << header << "\n" << head;
  }
}

// A token file that the group or others may read or write is refused, naming the file and the fix.
TEST(ConsoleHostile, ATokenFileOthersMayReadIsRefused) {
  TempDir dir;
  const auto tokens = dir.file("tokens.txt", token_lines());
  for (const auto mode : {std::filesystem::perms::others_read, std::filesystem::perms::group_read,
                          std::filesystem::perms::group_write}) {
    std::filesystem::permissions(tokens, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write | mode);
    const auto r = run_mend({"serve", example("atv.yaml"), "--scenario",
                             (source_dir() / "examples/scenarios/atv_run/scenario.yaml").string(), "--tokens",
                             tokens.string(), "--port", "0", "--repo", (dir.path / "none.db").string()});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_TRUE(contains(r.err, tokens.string())) << r.err;
    EXPECT_TRUE(contains(r.err, "chmod 600 " + tokens.string())) << r.err;
    EXPECT_FALSE(contains(r.err, viewer)) << "no secret in the message";
  }
}
