// The transport of the Chat Completions client: one libcurl POST with a connect and a whole-request timeout,
// and a body and headers read only up to their limits (answer_limit, header_limit) while they arrive.
#include <mend/llm/chat.hpp>

#include <curl/curl.h>

#include <algorithm>
#include <cctype>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>

namespace mend::llm {
namespace {

// What one exchange has received so far. A write or header callback that returns less than it was given, or
// a progress callback that returns non-zero, makes libcurl stop the transfer: that is how a limit ends it
// while the bytes arrive.
struct Receiver {
  HttpReply& reply;
  std::size_t header_bytes = 0;
  bool over_limit(std::size_t bytes, std::size_t limit, std::string_view what) {
    if (bytes <= limit) return false;
    stop(what, limit);
    return true;
  }
  void stop(std::string_view what, std::size_t limit) {
    reply.too_large = true;
    reply.transport_error = std::string(what) + " passed the limit of " + std::to_string(limit) + " bytes";
  }
};

// The decoded body: libcurl inflates gzip, br and zstd piece by piece before this sees it, so a compressed
// bomb stops here after answer_limit decoded bytes.
size_t append_body(char* data, size_t size, size_t count, void* out) {
  auto& in = *static_cast<Receiver*>(out);
  if (in.over_limit(in.reply.body.size() + size * count, answer_limit, "the answer, decoded,")) return 0;
  in.reply.body.append(data, size * count);
  return size * count;
}

// The body as it arrives on the wire, before decoding: compressed data that decodes to (almost) nothing
// must not be read for ever either.
int count_received(void* out, curl_off_t, curl_off_t received, curl_off_t, curl_off_t) {
  auto& in = *static_cast<Receiver*>(out);
  return in.over_limit(static_cast<std::size_t>(received), answer_limit, "the answer, as received,") ? 1 : 0;
}

// Header lines of the last response only (a redirect or a 100-continue starts a new block).
size_t append_header(char* data, size_t size, size_t count, void* out) {
  auto& in = *static_cast<Receiver*>(out);
  in.header_bytes += size * count;  // over every block: a server that never stops sending headers is stopped
  if (in.over_limit(in.header_bytes, header_limit, "the header lines of the answer")) return 0;
  auto& headers = in.reply.headers;
  std::string_view line(data, size * count);
  if (line.starts_with("HTTP/")) headers.clear();
  const std::size_t colon = line.find(':');
  if (colon != std::string_view::npos) {
    std::string name(line.substr(0, colon));
    std::ranges::transform(name, name.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    std::string_view value = line.substr(colon + 1);
    while (!value.empty() && (value.front() == ' ' || value.front() == '\t')) value.remove_prefix(1);
    while (!value.empty() && (value.back() == '\r' || value.back() == '\n' || value.back() == ' '))
      value.remove_suffix(1);
    headers.emplace_back(std::move(name), std::string(value));
  }
  return size * count;
}

struct CurlDeleter {
  void operator()(CURL* handle) const { curl_easy_cleanup(handle); }
  void operator()(curl_slist* list) const { curl_slist_free_all(list); }
};

}  // namespace

HttpReply Client::post(const std::string& body) const {
  static std::once_flag global_init;
  std::call_once(global_init, [] { curl_global_init(CURL_GLOBAL_DEFAULT); });
  HttpReply reply;
  Receiver receiver{reply};
  std::unique_ptr<CURL, CurlDeleter> curl(curl_easy_init());
  if (!curl) {
    reply.transport_error = "libcurl could not start a request";
    return reply;
  }
  std::unique_ptr<curl_slist, CurlDeleter> headers;
  const auto add_header = [&](const std::string& line) {
    headers.reset(curl_slist_append(headers.release(), line.c_str()));
  };
  add_header("Content-Type: application/json");
  add_header("Accept: application/json");
  add_header("Expect:");  // no 100-continue round trip for large prompts
  if (!config_.api_key.empty()) add_header("Authorization: Bearer " + config_.api_key.reveal());
  const std::string url = config_.endpoint();
  char error_buffer[CURL_ERROR_SIZE] = {};
  CURL* h = curl.get();
  curl_easy_setopt(h, CURLOPT_URL, url.c_str());
  curl_easy_setopt(h, CURLOPT_HTTPHEADER, headers.get());
  curl_easy_setopt(h, CURLOPT_POSTFIELDS, body.data());
  curl_easy_setopt(h, CURLOPT_POSTFIELDSIZE_LARGE, static_cast<curl_off_t>(body.size()));
  curl_easy_setopt(h, CURLOPT_WRITEFUNCTION, append_body);
  curl_easy_setopt(h, CURLOPT_WRITEDATA, &receiver);
  curl_easy_setopt(h, CURLOPT_HEADERFUNCTION, append_header);
  curl_easy_setopt(h, CURLOPT_HEADERDATA, &receiver);
  curl_easy_setopt(h, CURLOPT_XFERINFOFUNCTION, count_received);
  curl_easy_setopt(h, CURLOPT_XFERINFODATA, &receiver);
  curl_easy_setopt(h, CURLOPT_NOPROGRESS, 0L);
  // A declared length past the limit is refused before the body is read.
  curl_easy_setopt(h, CURLOPT_MAXFILESIZE_LARGE, static_cast<curl_off_t>(answer_limit));
  curl_easy_setopt(h, CURLOPT_CONNECTTIMEOUT_MS, static_cast<long>(config_.connect_timeout.count()));
  curl_easy_setopt(h, CURLOPT_TIMEOUT_MS, static_cast<long>(config_.request_timeout.count()));
  curl_easy_setopt(h, CURLOPT_NOSIGNAL, 1L);       // timeouts without SIGALRM, safe in threads
  curl_easy_setopt(h, CURLOPT_NOPROXY, "127.0.0.1,localhost,::1");  // a local server is never behind a proxy
  curl_easy_setopt(h, CURLOPT_ERRORBUFFER, error_buffer);
  // Whatever libcurl can decode (gzip, br, zstd): decoding is streamed and bounded by append_body.
  curl_easy_setopt(h, CURLOPT_ACCEPT_ENCODING, "");
  const CURLcode code = curl_easy_perform(h);
  if (code == CURLE_FILESIZE_EXCEEDED) receiver.stop("the answer's declared length (Content-Length)", answer_limit);
  if (reply.too_large) {
    reply.body.clear();
    reply.headers.clear();
    return reply;
  }
  if (code != CURLE_OK) {
    reply.timed_out = code == CURLE_OPERATION_TIMEDOUT;
    reply.transport_error = error_buffer[0] != '\0' ? error_buffer : curl_easy_strerror(code);
    reply.body.clear();
    return reply;
  }
  long status = 0;
  curl_easy_getinfo(h, CURLINFO_RESPONSE_CODE, &status);
  reply.status = static_cast<int>(status);
  return reply;
}

}  // namespace mend::llm
