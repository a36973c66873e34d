#include <mend/model/diagnostic.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <mutex>
#include <stdexcept>
#include <unordered_map>
#include <map>
#include <numeric>
#include <tuple>

namespace mend::model {
namespace {

// The table behind FileName: pages of names, allocated as needed and never freed, so a name is read without
// a lock (its index reaches a reader only after the name is in place); adding a name takes the lock.
class FileNames {
 public:
  static constexpr std::uint32_t page_size = 1024, pages = 4096;

  std::uint32_t intern(std::string_view name) {
    std::lock_guard lock(m_);
    if (auto found = index_.find(std::string(name)); found != index_.end()) return found->second;
    const std::uint32_t id = next_;
    if (id >= page_size * pages) throw std::length_error("more than 4 million distinct file names");
    auto& page = pages_[id / page_size];
    if (!page.load(std::memory_order_relaxed)) page.store(new std::string[page_size], std::memory_order_release);
    page.load(std::memory_order_relaxed)[id % page_size] = name;
    index_.emplace(name, id);
    ++next_;
    return id;
  }
  const std::string& at(std::uint32_t id) const { return pages_[id / page_size].load(std::memory_order_acquire)[id % page_size]; }

 private:
  std::mutex m_;
  std::unordered_map<std::string, std::uint32_t> index_;
  std::uint32_t next_ = 1;  // 0 is "no file"
  std::array<std::atomic<std::string*>, pages> pages_{};
};

FileNames& file_names() {
  static FileNames* table = new FileNames;  // never destroyed: marks may be read until the process ends
  return *table;
}

}  // namespace

FileName::FileName(std::string_view name) : id_(name.empty() ? 0 : file_names().intern(name)) {}

const std::string& FileName::str() const {
  static const std::string none;
  return id_ == 0 ? none : file_names().at(id_);
}

std::string SourceMark::str() const {
  std::string out = file.str();
  if (line > 0) {
    out += (out.empty() ? "line " : ":") + std::to_string(line);
    if (column > 0) out += ":" + std::to_string(column);
  }
  return out;
}

std::string Diagnostic::str() const {
  std::string out;
  if (mark.known()) out += mark.str() + ": ";
  out += severity == Severity::error ? "error: " : "warning: ";
  // Each part is bounded and escaped, so one finding is one line however long or odd the input it quotes.
  out += excerpt(message, 1000);
  if (count > 1) out += " (" + std::to_string(count) + " times)";
  if (!node_path.empty()) out += " [at " + excerpt(node_path, 200) + "]";
  if (!hint.empty()) out += " (fix: " + excerpt(hint, 300) + ")";
  if (!code.empty()) out += " [" + code + "]";
  return out;
}

void Diagnostics::error(std::string code, std::string message, SourceMark mark, std::string node_path,
                        std::string hint) {
  items.push_back({Severity::error, std::move(code), std::move(message), std::move(mark), std::move(node_path),
                   std::move(hint)});
}

void Diagnostics::warning(std::string code, std::string message, SourceMark mark, std::string node_path,
                          std::string hint) {
  items.push_back({Severity::warning, std::move(code), std::move(message), std::move(mark), std::move(node_path),
                   std::move(hint)});
}

void Diagnostics::append(const Diagnostics& other) {
  items.insert(items.end(), other.items.begin(), other.items.end());
}

bool Diagnostics::has_errors() const { return error_count() > 0; }

namespace {
std::size_t count_of(const std::vector<Diagnostic>& items, Severity severity) {
  return std::accumulate(items.begin(), items.end(), std::size_t{0}, [&](std::size_t sum, const Diagnostic& d) {
    return d.severity == severity ? sum + d.count : sum;
  });
}
}  // namespace

std::size_t Diagnostics::error_count() const { return count_of(items, Severity::error); }

std::size_t Diagnostics::warning_count() const { return count_of(items, Severity::warning); }

Diagnostics Diagnostics::summarised(std::size_t per_code) const {
  using Kind = std::pair<Severity, std::string>;
  Diagnostics out;
  std::map<std::tuple<Severity, std::string, std::string, std::string>, std::size_t> same;  // -> index in out
  std::map<Kind, std::size_t> listed;                                                       // lines per code
  std::map<Kind, std::size_t> rest;                                                         // -> index in out
  for (const auto& d : items) {
    const auto key = std::tie(d.severity, d.code, d.message, d.hint);
    if (auto it = same.find(key); it != same.end()) {
      out.items[it->second].count += d.count;
      continue;
    }
    const Kind kind{d.severity, d.code};
    if (listed[kind] < per_code) {
      ++listed[kind];
      same.emplace(key, out.items.size());
      out.items.push_back(d);
    } else if (auto it = rest.find(kind); it != rest.end()) {
      out.items[it->second].count += d.count;
    } else {
      rest.emplace(kind, out.items.size());
      out.items.push_back({d.severity, d.code, "further findings of this kind, not listed one by one", {}, {}, {},
                           d.count});
    }
  }
  return out;
}

std::string Diagnostics::str() const {
  std::string out;
  for (const auto& d : summarised().items) out += d.str() + "\n";
  return out;
}

std::string excerpt(std::string_view text, std::size_t max_bytes) {
  static constexpr char hex[] = "0123456789abcdef";
  std::string out;
  std::size_t i = 0;
  while (i < text.size() && out.size() < max_bytes) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
      ++i;
      continue;
    }
    // A whole UTF-8 character, or the escape of one byte that does not start one.
    const std::size_t length = c >= 0xf0 && c < 0xf8 ? 4 : c >= 0xe0 ? 3 : c >= 0xc2 ? 2 : 1;
    bool character = c >= 0x80 && length > 1 && i + length <= text.size();
    for (std::size_t k = 1; character && k < length; ++k)
      character = (static_cast<unsigned char>(text[i + k]) & 0xc0) == 0x80;
    if (character) {
      if (out.size() + length > max_bytes) break;
      out.append(text.substr(i, length));
      i += length;
      continue;
    }
    switch (c) {
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      case '\0': out += "\\0"; break;
      default: out += std::string("\\x") + hex[c >> 4] + hex[c & 0xf];
    }
    ++i;
  }
  if (i < text.size()) out += "... (" + std::to_string(text.size()) + " bytes)";
  return out;
}

std::string Error::str() const {
  std::string out = message;
  if (!details.items.empty()) out += "\n" + details.str();
  return out;
}

}  // namespace mend::model
