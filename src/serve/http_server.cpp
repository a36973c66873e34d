#include <mend/serve/http_server.hpp>

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/epoll.h>
#include <sys/eventfd.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <sstream>

namespace mend::serve::http {
namespace {

using Clock = std::chrono::steady_clock;

// Every answer forbids being framed by another page and content sniffing.
constexpr const char* protective_headers =
    "X-Frame-Options: DENY\r\nContent-Security-Policy: frame-ancestors 'none'\r\nX-Content-Type-Options: nosniff\r\n";

// After the last answer on a connection the server stops sending and discards what still comes, for at
// most this long and this much, so that the client reads the answer before the connection is reset.
constexpr double linger_s = 1;
constexpr std::size_t linger_bytes = 1 << 20;
// How often the loop looks at deadlines and event streams.
constexpr int tick_ms = 50;

Clock::time_point from_now(double seconds) {
  return Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

std::string lower(std::string_view text) {
  std::string out(text);
  for (char& ch : out) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return out;
}

std::string_view trim(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
  return text;
}

bool is_token(std::string_view text) {
  if (text.empty()) return false;
  return std::all_of(text.begin(), text.end(), [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) || std::strchr("!#$%&'*+-.^_`|~", ch);
  });
}

// %XX escapes (and '+' as a space in a query); nothing when an escape is malformed or decodes to NUL.
std::optional<std::string> decode(std::string_view text, bool query) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '%') {
      unsigned value = 0;
      if (i + 2 >= text.size()) return std::nullopt;
      const auto [end, ec] = std::from_chars(text.data() + i + 1, text.data() + i + 3, value, 16);
      if (ec != std::errc() || end != text.data() + i + 3 || value == 0) return std::nullopt;
      out += static_cast<char>(value);
      i += 2;
    } else {
      out += query && text[i] == '+' ? ' ' : text[i];
    }
  }
  return out;
}

const char* reason(int status) {
  switch (status) {
    case 100: return "Continue";
    case 200: return "OK";
    case 202: return "Accepted";
    case 400: return "Bad Request";
    case 401: return "Unauthorized";
    case 403: return "Forbidden";
    case 404: return "Not Found";
    case 408: return "Request Timeout";
    case 409: return "Conflict";
    case 413: return "Payload Too Large";
    case 414: return "URI Too Long";
    case 422: return "Unprocessable Entity";
    case 431: return "Request Header Fields Too Large";
    case 500: return "Internal Server Error";
    case 501: return "Not Implemented";
    case 503: return "Service Unavailable";
    case 505: return "HTTP Version Not Supported";
    default: return "Unknown";
  }
}

std::string content_type_of(const std::filesystem::path& file) {
  const std::string ext = file.extension().string();
  if (ext == ".html") return "text/html; charset=utf-8";
  if (ext == ".js" || ext == ".mjs") return "text/javascript; charset=utf-8";
  if (ext == ".css") return "text/css; charset=utf-8";
  if (ext == ".svg") return "image/svg+xml";
  if (ext == ".json") return "application/json";
  if (ext == ".png") return "image/png";
  if (ext == ".ico") return "image/x-icon";
  return "application/octet-stream";
}

std::string head_of(const Response& r, bool keep_alive) {
  std::string out = "HTTP/1.1 " + std::to_string(r.status) + " " + reason(r.status) + "\r\n";
  out += "Content-Type: " + (r.stream ? std::string("text/event-stream") : r.content_type) + "\r\n";
  if (r.stream) out += "Transfer-Encoding: chunked\r\nCache-Control: no-cache\r\n";
  else out += "Content-Length: " + std::to_string(r.body.size()) + "\r\n";
  for (const auto& [name, value] : r.headers) out += name + ": " + value + "\r\n";
  out += protective_headers;
  out += keep_alive && !r.stream ? "Connection: keep-alive\r\n\r\n" : "Connection: close\r\n\r\n";
  return out;
}

std::string chunk(std::string_view data) {
  char size[20];
  const int n = std::snprintf(size, sizeof size, "%zx\r\n", data.size());
  return std::string(size, static_cast<std::size_t>(n)) + std::string(data) + "\r\n";
}

}  // namespace

std::string Request::get_header_value(std::string_view name) const {
  const std::string key = lower(name);
  for (const auto& [n, v] : headers)
    if (n == key) return v;
  return {};
}

std::string Request::get_param_value(const std::string& name) const {
  const auto at = params.find(name);
  return at == params.end() ? std::string() : at->second;
}

// One client connection, as the loop sees it.
struct Server::Connection {
  enum class Phase { head, body, handling, writing, streaming, lingering };
  std::uint64_t id = 0;
  int fd = -1;
  std::string address;
  Phase phase = Phase::head;
  std::string in;   // read and not yet consumed; never more than the head limit plus one read
  std::string out;  // to send
  Clock::time_point deadline;
  Clock::time_point began;  // of the current request (or of waiting for one)
  std::uint32_t watching = 0;
  bool keep_alive = true, close_after = false;
  std::size_t discarded = 0;
  // The request whose head was read, and how its body comes.
  Request request;
  bool chunked = false;
  std::size_t remaining = 0;  // bytes of the body (or of the current chunk) still to come
  enum class Chunk { size, data, data_end, trailer } chunk = Chunk::size;
  StreamSource stream;
};

Server::Server(Limits limits) : limits_(limits) {}

Server::~Server() { stop(); }

void Server::Get(const std::string& pattern, Handler handler) {
  routes_.push_back({"GET", pattern, std::regex(pattern), std::move(handler)});
}
void Server::Post(const std::string& pattern, Handler handler) {
  routes_.push_back({"POST", pattern, std::regex(pattern), std::move(handler)});
}
std::vector<Server::RouteName> Server::routes() const {
  std::vector<RouteName> out;
  for (const auto& r : routes_) out.push_back({r.method, r.text});
  return out;
}

std::expected<int, std::string> Server::listen(const std::string& host, int port) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_PASSIVE | AI_NUMERICSERV;
  addrinfo* found = nullptr;
  const std::string service = std::to_string(port);
  if (::getaddrinfo(host.c_str(), service.c_str(), &hints, &found) != 0 || !found)
    return std::unexpected("'" + host + "' is not an address of this machine");
  for (addrinfo* a = found; a && listener_ < 0; a = a->ai_next) {
    const int fd = ::socket(a->ai_family, a->ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC, a->ai_protocol);
    if (fd < 0) continue;
    const int yes = 1;
    ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    if (::bind(fd, a->ai_addr, a->ai_addrlen) == 0 && ::listen(fd, 1024) == 0) listener_ = fd;
    else ::close(fd);
  }
  ::freeaddrinfo(found);
  if (listener_ < 0) return std::unexpected(std::string(std::strerror(errno)));
  sockaddr_storage bound{};
  socklen_t size = sizeof bound;
  ::getsockname(listener_, reinterpret_cast<sockaddr*>(&bound), &size);
  return ntohs(bound.ss_family == AF_INET6 ? reinterpret_cast<sockaddr_in6*>(&bound)->sin6_port
                                           : reinterpret_cast<sockaddr_in*>(&bound)->sin_port);
}

void Server::start() {
  // Each connection is a descriptor: make sure the limit on connections, not the descriptors, is what binds.
  rlimit files{};
  if (::getrlimit(RLIMIT_NOFILE, &files) == 0 && files.rlim_cur < limits_.connections + 64) {
    files.rlim_cur = std::min<rlim_t>(files.rlim_max, limits_.connections + 64);
    ::setrlimit(RLIMIT_NOFILE, &files);
  }
  epoll_ = ::epoll_create1(EPOLL_CLOEXEC);
  wake_ = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  epoll_event e{EPOLLIN, {.u64 = 0}};
  ::epoll_ctl(epoll_, EPOLL_CTL_ADD, listener_, &e);
  e.data.u64 = 1;
  ::epoll_ctl(epoll_, EPOLL_CTL_ADD, wake_, &e);
  for (std::size_t i = 0; i < std::max<std::size_t>(1, limits_.workers); ++i) workers_.emplace_back([this] { work(); });
  loop_thread_ = std::thread([this] { loop(); });
}

void Server::stop() {
  if (stopping_.exchange(true)) return;
  {
    std::lock_guard lock(m_);
    work_ready_.notify_all();
  }
  if (wake_ >= 0) {
    const std::uint64_t one = 1;
    [[maybe_unused]] auto n = ::write(wake_, &one, sizeof one);
  }
  if (loop_thread_.joinable()) loop_thread_.join();
  for (auto& w : workers_) w.join();
  workers_.clear();
  // A stream ends with its last chunk, so that its client sees a finished answer rather than a cut one.
  for (auto& [id, c] : connections_) {
    if (c->phase == Connection::Phase::streaming) {
      c->out += "0\r\n\r\n";
      [[maybe_unused]] auto n = ::send(c->fd, c->out.data(), c->out.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
    }
    ::close(c->fd);
  }
  connections_.clear();
  for (int fd : {listener_, epoll_, wake_})
    if (fd >= 0) ::close(fd);
  listener_ = epoll_ = wake_ = -1;
}

// --- the workers ---------------------------------------------------------------------------------------

void Server::work() {
  for (;;) {
    Job job;
    {
      std::unique_lock lock(m_);
      work_ready_.wait(lock, [&] { return stopping_ || !jobs_.empty(); });
      if (stopping_) return;
      job = std::move(jobs_.front());
      jobs_.pop_front();
    }
    Response response = dispatch(job.request);
    {
      std::lock_guard lock(m_);
      done_.push_back({job.connection, std::move(response)});
    }
    const std::uint64_t one = 1;
    [[maybe_unused]] auto n = ::write(wake_, &one, sizeof one);
  }
}

Response Server::dispatch(Request& request) const {
  Response res;
  try {
    for (const auto& route : routes_) {
      if (route.method != request.method || !std::regex_match(request.path, request.matches, route.pattern)) continue;
      route.handler(request, res);
      return res;
    }
    if (request.method == "GET" && !files_.empty()) {
      const std::string relative = request.path == "/" ? "index.html" : request.path.substr(1);
      const bool inside = relative.find("..") == std::string::npos && relative.find('\\') == std::string::npos &&
                          !relative.starts_with('/');
      const auto file = files_ / relative;
      std::error_code ec;
      if (inside && std::filesystem::is_regular_file(file, ec)) {
        std::ifstream in(file, std::ios::binary);
        std::ostringstream text;
        text << in.rdbuf();
        res.set_content(text.str(), content_type_of(file));
        return res;
      }
    }
    const std::string shown = request.path.substr(0, 80) + (request.path.size() > 80 ? "..." : "");
    res.status = 404;
    if (refusal_) refusal_(res, 404, "there is no " + request.method + " " + shown);
  } catch (...) {
    res = Response{};
    res.status = 500;
    if (refusal_) refusal_(res, 500, "internal error");
  }
  return res;
}

// --- the loop ------------------------------------------------------------------------------------------

void Server::loop() {
  std::vector<epoll_event> ready(256);
  auto last_tick = Clock::now();
  while (!stopping_) {
    const int n = ::epoll_wait(epoll_, ready.data(), static_cast<int>(ready.size()), tick_ms);
    for (int i = 0; i < n; ++i) {
      const std::uint64_t key = ready[i].data.u64;
      if (key == 0) {
        accept_all();
      } else if (key == 1) {
        std::uint64_t count = 0;
        [[maybe_unused]] auto r = ::read(wake_, &count, sizeof count);
        std::deque<Done> finished;
        {
          std::lock_guard lock(m_);
          finished.swap(done_);
        }
        for (auto& d : finished) {
          const auto at = connections_.find(d.connection);
          if (at != connections_.end()) answer(*at->second, std::move(d.response));
        }
      } else {
        const auto at = connections_.find(key);
        if (at == connections_.end()) continue;
        Connection& c = *at->second;
        // Reset or gone: there is no one to answer (whatever a worker is doing for it).
        if (ready[i].events & (EPOLLHUP | EPOLLERR)) close(c);
        else if (ready[i].events & EPOLLIN) on_readable(c);
        if (connections_.contains(key) && (ready[i].events & EPOLLOUT)) on_writable(c);
      }
    }
    // Deadlines and streams once a tick, however many events come (a flood must not make the loop scan
    // every connection for each read).
    if (const auto now = Clock::now(); now - last_tick >= std::chrono::milliseconds(tick_ms)) {
      last_tick = now;
      feed_streams();
      expire(now);
    }
  }
}

void Server::accept_all() {
  for (;;) {
    sockaddr_storage peer{};
    socklen_t size = sizeof peer;
    const int fd = ::accept4(listener_, reinterpret_cast<sockaddr*>(&peer), &size, SOCK_NONBLOCK | SOCK_CLOEXEC);
    if (fd < 0) return;  // none waiting (or out of descriptors: the backlog holds them)
    char text[INET6_ADDRSTRLEN] = "?";
    if (peer.ss_family == AF_INET)
      ::inet_ntop(AF_INET, &reinterpret_cast<sockaddr_in*>(&peer)->sin_addr, text, sizeof text);
    else if (peer.ss_family == AF_INET6)
      ::inet_ntop(AF_INET6, &reinterpret_cast<sockaddr_in6*>(&peer)->sin6_addr, text, sizeof text);
    if (!make_room(text)) {
      ::close(fd);
      continue;
    }
    const int yes = 1;
    ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &yes, sizeof yes);
    auto c = std::make_unique<Connection>();
    c->id = ++next_id_;
    c->fd = fd;
    c->address = text;
    ++per_address_[c->address];
    Connection& added = *c;
    connections_.emplace(c->id, std::move(c));
    epoll_event e{0, {.u64 = added.id}};
    ::epoll_ctl(epoll_, EPOLL_CTL_ADD, fd, &e);
    begin_request(added);
  }
}

// When the address, or the server, has its most connections: the oldest one that is only waiting for a
// request (or still sending one) makes room, so that clients which never finish cannot keep others out.
// Connections being answered or streaming are never dropped for this; with only those, the new one is refused.
bool Server::make_room(const std::string& address) {
  const bool address_full = per_address_[address] >= limits_.per_address;
  if (!address_full && connections_.size() < limits_.connections) return true;
  Connection* oldest = nullptr;
  for (auto& [id, c] : connections_) {
    if (c->phase != Connection::Phase::head && c->phase != Connection::Phase::body) continue;
    if (address_full && c->address != address) continue;
    if (!oldest || c->began < oldest->began) oldest = c.get();
  }
  if (!oldest) return false;
  close(*oldest);
  return true;
}

void Server::begin_request(Connection& c) {
  c.phase = Connection::Phase::head;
  c.request = Request{};
  c.chunked = false;
  c.remaining = 0;
  c.chunk = Connection::Chunk::size;
  c.began = Clock::now();
  c.deadline = from_now(limits_.request_s);
  watch(c);
  if (!c.in.empty()) advance(c);  // a pipelined request
}

void Server::watch(Connection& c) {
  using P = Connection::Phase;
  std::uint32_t wanted = 0;
  if (c.phase == P::head || c.phase == P::body || c.phase == P::streaming || c.phase == P::lingering) wanted |= EPOLLIN;
  if (!c.out.empty()) wanted |= EPOLLOUT;
  if (wanted == c.watching) return;
  epoll_event e{wanted, {.u64 = c.id}};
  ::epoll_ctl(epoll_, EPOLL_CTL_MOD, c.fd, &e);
  c.watching = wanted;
}

void Server::close(Connection& c) {
  if (c.phase == Connection::Phase::streaming) --streams_;
  ::epoll_ctl(epoll_, EPOLL_CTL_DEL, c.fd, nullptr);
  ::close(c.fd);
  if (--per_address_[c.address] == 0) per_address_.erase(c.address);
  connections_.erase(c.id);  // c is gone from here on
}

void Server::on_readable(Connection& c) {
  using P = Connection::Phase;
  char buffer[16 * 1024];
  // Reads only while the connection may take bytes: a head or a body being read, or bytes to discard.
  for (;;) {
    if (c.phase == P::head || c.phase == P::body) {
      if (c.in.size() > limits_.head + sizeof buffer) return;  // advance() refuses it first
    } else if (c.phase != P::streaming && c.phase != P::lingering) {
      return;
    }
    const auto n = ::recv(c.fd, buffer, sizeof buffer, 0);
    if (n == 0 || (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) return close(c);
    if (n < 0) return;
    if (c.phase == P::streaming) continue;  // a stream client has nothing to say
    if (c.phase == P::lingering) {
      c.discarded += static_cast<std::size_t>(n);
      if (c.discarded > linger_bytes) return close(c);
      continue;
    }
    c.in.append(buffer, static_cast<std::size_t>(n));
    const std::uint64_t id = c.id;
    advance(c);
    if (!connections_.contains(id)) return;
  }
}

void Server::advance(Connection& c) {
  using P = Connection::Phase;
  if (c.phase == P::body) return read_body(c);
  if (c.phase != P::head) return;
  // Blank lines before a request are allowed (RFC 9112 2.2).
  const auto start = c.in.find_first_not_of("\r\n");
  if (start == std::string::npos) return c.in.clear();
  if (start) c.in.erase(0, start);
  const auto line_end = c.in.find('\n');
  if (line_end == std::string::npos ? c.in.size() > limits_.request_line : line_end > limits_.request_line)
    return refuse(c, 414, "the request line is longer than " + std::to_string(limits_.request_line) + " bytes");
  // The head ends at an empty line; until it does, it may not pass the limits.
  std::size_t end = std::string::npos, lines = 0;
  for (std::size_t at = line_end; at != std::string::npos; at = c.in.find('\n', at + 1)) {
    const std::size_t next = at + 1;
    if (next < c.in.size() && c.in[next] == '\n') {
      end = next + 1;
      break;
    }
    if (next + 1 < c.in.size() && c.in[next] == '\r' && c.in[next + 1] == '\n') {
      end = next + 2;
      break;
    }
    if (++lines > limits_.header_lines)
      return refuse(c, 431, "the request has more than " + std::to_string(limits_.header_lines) + " header lines");
  }
  if (end == std::string::npos ? c.in.size() > limits_.head : end > limits_.head)
    return refuse(c, 431, "the request head is larger than " + std::to_string(limits_.head) + " bytes");
  if (end == std::string::npos) return;

  // The head is whole: read it.
  std::istringstream head(c.in.substr(0, end));
  c.in.erase(0, end);
  std::string line;
  std::getline(head, line);
  if (line.ends_with('\r')) line.pop_back();
  const auto sp1 = line.find(' '), sp2 = line.rfind(' ');
  if (sp1 == std::string::npos || sp1 == sp2)
    return refuse(c, 400, "the request line is not METHOD TARGET HTTP/1.1");
  Request& r = c.request;
  r.method = line.substr(0, sp1);
  const std::string target = line.substr(sp1 + 1, sp2 - sp1 - 1), version = line.substr(sp2 + 1);
  if (!is_token(r.method) || target.empty() || target.front() != '/' || target.find(' ') != std::string::npos)
    return refuse(c, 400, "the request line is not METHOD TARGET HTTP/1.1");
  if (version != "HTTP/1.1" && version != "HTTP/1.0") return refuse(c, 505, "only HTTP/1.0 and HTTP/1.1 are spoken");
  const auto query_at = target.find('?');
  auto path = decode(std::string_view(target).substr(0, query_at), false);
  if (!path) return refuse(c, 400, "the path has a malformed %-escape");
  r.path = std::move(*path);
  if (query_at != std::string::npos) {
    std::istringstream query(target.substr(query_at + 1));
    for (std::string pair; std::getline(query, pair, '&');) {
      if (pair.empty()) continue;
      const auto eq = pair.find('=');
      auto key = decode(std::string_view(pair).substr(0, eq), true);
      auto value = decode(eq == std::string::npos ? std::string_view() : std::string_view(pair).substr(eq + 1), true);
      if (!key || !value) return refuse(c, 400, "the query has a malformed %-escape");
      r.params.emplace(std::move(*key), std::move(*value));
    }
  }
  while (std::getline(head, line)) {
    if (line.ends_with('\r')) line.pop_back();
    if (line.empty()) break;
    const auto colon = line.find(':');
    if (colon == std::string::npos || !is_token(std::string_view(line).substr(0, colon)) ||
        line.find_first_of(std::string_view("\r\0", 2)) != std::string::npos)
      return refuse(c, 400, "a header line is not NAME: VALUE");
    r.headers.emplace_back(lower(std::string_view(line).substr(0, colon)),
                           std::string(trim(std::string_view(line).substr(colon + 1))));
  }
  const std::string connection = lower(r.get_header_value("connection"));
  c.keep_alive = version == "HTTP/1.1" ? connection.find("close") == std::string::npos
                                       : connection.find("keep-alive") != std::string::npos;

  // How the body comes; refused before any of it is read when it cannot be taken.
  const std::string coding = lower(r.get_header_value("transfer-encoding"));
  std::optional<std::size_t> length;
  for (const auto& [name, value] : r.headers) {
    if (name != "content-length") continue;
    std::size_t n = 0;
    const auto [p, ec] = std::from_chars(value.data(), value.data() + value.size(), n);
    if (value.empty() || ec != std::errc() || p != value.data() + value.size() || (length && *length != n))
      return refuse(c, 400, "the Content-Length is not one whole number");
    length = n;
  }
  if (!coding.empty() && coding != "chunked")
    return refuse(c, 501, "the body's transfer coding '" + coding.substr(0, 40) + "' is not supported; send it chunked or with a Content-Length");
  if (!coding.empty() && length) return refuse(c, 400, "a request has a Content-Length or is chunked, not both");
  c.chunked = !coding.empty();
  c.remaining = length.value_or(0);
  const bool has_body = c.chunked || c.remaining > 0;
  // An answer made before the body always closes the connection: the body is never read, and no client
  // gets answer after answer without a worker's pause (each answered request is read again from the loop).
  if (head_check_) {
    if (auto early = head_check_(r)) {
      c.close_after = true;
      return answer(c, std::move(*early));
    }
  }
  if (c.remaining > limits_.body)
    return refuse(c, 413, "the request body is larger than " + std::to_string(limits_.body) + " bytes");
  if (has_body && lower(r.get_header_value("expect")) == "100-continue") c.out += "HTTP/1.1 100 Continue\r\n\r\n";
  c.phase = P::body;
  read_body(c);
}

// Takes the body from what was read, chunk by chunk when chunked; the whole request then goes to a worker.
void Server::read_body(Connection& c) {
  using C = Connection::Chunk;
  std::string& body = c.request.body;
  // Moves what has arrived of the current stretch (c.remaining bytes) into the body; true once it is whole.
  const auto take_stretch = [&] {
    const std::size_t take = std::min(c.remaining, c.in.size());
    body.append(c.in, 0, take);
    c.in.erase(0, take);
    c.remaining -= take;
    return c.remaining == 0;
  };
  while (c.chunked) {
    if (c.chunk == C::size || c.chunk == C::trailer || c.chunk == C::data_end) {
      const auto eol = c.in.find('\n');
      if (eol == std::string::npos ? c.in.size() > 1024 : eol > 1024)
        return refuse(c, 400, "a chunk's size line is longer than 1024 bytes");
      if (eol == std::string::npos) {
        watch(c);
        return;
      }
      std::string line = c.in.substr(0, eol);
      c.in.erase(0, eol + 1);
      if (line.ends_with('\r')) line.pop_back();
      if (c.chunk == C::data_end) {
        if (!line.empty()) return refuse(c, 400, "a chunk does not end where its size says");
        c.chunk = C::size;
      } else if (c.chunk == C::trailer) {
        if (line.empty()) break;  // trailers are read and not kept
      } else {
        const std::string_view digits = trim(std::string_view(line).substr(0, line.find(';')));
        std::size_t size = 0;
        const auto [p, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), size, 16);
        if (digits.empty() || ec != std::errc() || p != digits.data() + digits.size())
          return refuse(c, 400, "a chunk's size is not a hexadecimal number");
        if (size > limits_.body || body.size() + size > limits_.body)
          return refuse(c, 413, "the request body is larger than " + std::to_string(limits_.body) + " bytes");
        c.remaining = size;
        c.chunk = size == 0 ? C::trailer : C::data;
      }
    } else {
      if (!take_stretch()) {
        watch(c);
        return;
      }
      c.chunk = C::data_end;
    }
  }
  if (!c.chunked && !take_stretch()) {
    watch(c);
    return;
  }
  // Whole: to a worker, unless too many already wait.
  {
    std::lock_guard lock(m_);
    if (jobs_.size() < limits_.queued) {
      c.phase = Connection::Phase::handling;
      jobs_.push_back({c.id, std::move(c.request)});
      work_ready_.notify_one();
      watch(c);
      return;
    }
  }
  refuse(c, 503, "the console is busy; try again in a moment");
}

// The server's own refusals close the connection after them: what follows on it cannot be trusted to be
// the start of a request.
void Server::refuse(Connection& c, int status, const std::string& message) {
  Response res;
  res.status = status;
  if (refusal_) refusal_(res, status, message);
  c.close_after = true;
  answer(c, std::move(res));
}

void Server::answer(Connection& c, Response response) {
  if (response.stream && streams_ >= limits_.streams) {
    response = Response{};
    response.status = 503;
    if (refusal_) refusal_(response, 503, "the console has " + std::to_string(limits_.streams) + " event streams open; try again later");
    c.close_after = true;
  }
  const bool keep_alive = c.keep_alive && !c.close_after;
  c.out += head_of(response, keep_alive);
  if (response.stream) {
    ++streams_;
    c.phase = Connection::Phase::streaming;
    c.stream = std::move(response.stream);
    c.in.clear();
    return feed(c);  // the first part at once
  } else {
    c.out += response.body;
    c.phase = Connection::Phase::writing;
    c.close_after = !keep_alive;
  }
  c.deadline = from_now(limits_.request_s);
  const std::uint64_t id = c.id;
  on_writable(c);
  if (connections_.contains(id)) watch(c);
}

void Server::on_writable(Connection& c) {
  while (!c.out.empty()) {
    const auto n = ::send(c.fd, c.out.data(), c.out.size(), MSG_NOSIGNAL);
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) break;
    if (n <= 0) return close(c);
    c.out.erase(0, static_cast<std::size_t>(n));
    c.deadline = from_now(limits_.request_s);
  }
  if (c.out.empty()) c.out.shrink_to_fit();  // a large answer's buffer is not kept for the next request
  if (c.out.empty() && c.phase == Connection::Phase::writing) return finish_output(c);
  watch(c);
}

// The answer is sent: the next request on the connection, or a lingering close.
void Server::finish_output(Connection& c) {
  if (!c.close_after) return begin_request(c);
  ::shutdown(c.fd, SHUT_WR);
  c.phase = Connection::Phase::lingering;
  c.in.clear();
  c.deadline = from_now(linger_s);
  watch(c);
}

// Gives a stream what its source has now, unless the client is behind; drops a client too far behind.
void Server::feed(Connection& c) {
  if (c.out.size() <= limits_.stream_backlog / 2) {
    if (auto next = c.stream()) {
      if (!next->empty()) c.out += chunk(*next);
    } else {
      --streams_;
      c.out += "0\r\n\r\n";
      c.phase = Connection::Phase::writing;
      c.close_after = true;
      c.deadline = from_now(limits_.request_s);
    }
  }
  if (c.out.size() > limits_.stream_backlog) return close(c);
  on_writable(c);
}

void Server::feed_streams() {
  std::vector<std::uint64_t> open;
  for (auto& [id, c] : connections_)
    if (c->phase == Connection::Phase::streaming) open.push_back(id);
  for (std::uint64_t id : open) feed(*connections_.at(id));
}

// Requests that do not arrive whole in time get 408; idle connections and finished lingering closes end.
void Server::expire(Clock::time_point now) {
  std::vector<std::uint64_t> late;
  for (auto& [id, c] : connections_)
    if (c->phase != Connection::Phase::handling && c->phase != Connection::Phase::streaming && now > c->deadline)
      late.push_back(id);
  for (std::uint64_t id : late) {
    Connection& c = *connections_.at(id);
    const bool waiting = c.phase == Connection::Phase::head && c.in.empty();
    if (waiting || c.phase == Connection::Phase::writing || c.phase == Connection::Phase::lingering) close(c);
    else refuse(c, 408, "the request did not arrive whole within " + std::to_string(limits_.request_s).substr(0, 4) + " s");
  }
}

}  // namespace mend::serve::http
