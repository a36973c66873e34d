// Retrieval: the words of an entry in an FTS5 index ranked by BM25, and the signals beside them.
#include <mend/repository/repository.hpp>

#include "database.hpp"
#include "schema.hpp"

#include <mend/model/id_text.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <map>
#include <utility>

namespace mend::repository {
namespace {

using model::ErrorKind;

// How much each signal adds to the text relevance (which is at most 1). Words decide; among entries with
// similar words, the same category, agent kind, station and cell come first.
constexpr double category_weight = 0.5;
constexpr double agent_kind_weight = 0.25;
constexpr double station_weight = 0.25;
constexpr double cell_weight = 0.25;

// English function words: in descriptions they match everything and say nothing about the contingency.
constexpr std::array<std::string_view, 32> stop_words{
    "an",   "and",  "are", "as",   "at",   "be",   "by",  "do",   "does", "for", "from",
    "has",  "have", "in",  "into", "is",   "it",   "its", "no",   "not",  "of",  "on",
    "onto", "or",   "so",  "that", "the",  "then", "to",  "was",  "were", "with"};

bool alphanumeric(char c) { return std::isalnum(static_cast<unsigned char>(c)) || static_cast<unsigned char>(c) >= 0x80; }

void add_word(std::string piece, std::vector<std::string>& out) {
  while (!piece.empty() && std::isdigit(static_cast<unsigned char>(piece.back()))) piece.pop_back();
  if (piece.size() < 2) return;
  for (auto& c : piece) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (std::find(stop_words.begin(), stop_words.end(), piece) != stop_words.end()) return;
  if (std::find(out.begin(), out.end(), piece) == out.end()) out.push_back(std::move(piece));
}

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : " ") + w;
  return out;
}

std::vector<std::string> contingency_words(const model::Contingency& c) {
  std::vector<std::string> out;
  for (const auto* field : {&c.name, &c.description, &c.failed, &c.part})
    for (auto& w : search_words(*field))
      if (std::find(out.begin(), out.end(), w) == out.end()) out.push_back(std::move(w));
  return out;
}

}  // namespace

std::vector<std::string> search_words(std::string_view text) {
  std::vector<std::string> out;
  for (const auto& word : model::id_words(text)) {
    std::string piece;
    const std::string_view w = word.text;
    for (std::size_t i = 0; i < w.size(); ++i) {
      const bool boundary = !alphanumeric(w[i]) ||
                            (i > 0 && std::islower(static_cast<unsigned char>(w[i - 1])) &&
                             std::isupper(static_cast<unsigned char>(w[i])));
      if (boundary) add_word(std::exchange(piece, {}), out);
      if (alphanumeric(w[i])) piece += w[i];
    }
    add_word(std::move(piece), out);
  }
  return out;
}

namespace detail {

std::expected<void, model::Error> index_words(const Connection& db, long long id, const procedure::Procedure& p) {
  auto s = db.prepare("INSERT INTO procedure_words (rowid, name, description, failed, part) VALUES (?1, ?2, ?3, ?4, ?5)",
                      ErrorKind::unwritable);
  if (!s) return std::unexpected(s.error());
  auto names = search_words(p.contingency.name);
  for (auto& w : search_words(p.name))
    if (std::find(names.begin(), names.end(), w) == names.end()) names.push_back(std::move(w));
  s->bind(1, id).bind(2, joined(names)).bind(3, joined(search_words(p.contingency.description)));
  s->bind(4, joined(search_words(p.contingency.failed))).bind(5, joined(search_words(p.contingency.part)));
  return s->run();
}

}  // namespace detail

std::expected<std::vector<Match>, model::Error> Repository::search(const Query& query) const {
  const auto words = contingency_words(query.contingency);
  std::map<EntryId, double> relevance;
  double best = 0;
  if (!words.empty()) {
    std::string match;
    for (const auto& w : words) match += (match.empty() ? "\"" : " OR \"") + w + "\"";  // words hold no quotes
    // bm25 is lower for better matches; the names weigh twice the other columns.
    auto s = db_->db.prepare(
        "SELECT p.id, -bm25(procedure_words, 2.0, 1.0, 1.0, 1.0) FROM procedure_words "
        "JOIN procedures p ON p.id = procedure_words.rowid WHERE procedure_words MATCH ?1 AND p.status = 'approved' "
        "AND (?2 OR p.simulated = 0)",
        ErrorKind::unreadable);
    if (!s) return std::unexpected(s.error());
    s->bind(1, match).bind(2, static_cast<long long>(query.use == Use::simulation));
    for (;;) {
      auto row = s->step();
      if (!row) return std::unexpected(row.error());
      if (!*row) break;
      relevance[s->integer(0)] = s->real(1);
      best = std::max(best, s->real(1));
    }
  }
  auto approved = list({.status = Status::approved});
  if (!approved) return std::unexpected(approved.error());
  std::vector<Match> found;
  for (auto& e : *approved) {
    if (query.use == Use::real && e.review && e.review->simulated) continue;
    Match m;
    const auto r = relevance.find(e.id);
    m.text = r != relevance.end() && best > 0 ? r->second / best : 0;
    const auto& c = e.procedure.contingency;
    m.same_category = query.contingency.category && c.category == query.contingency.category;
    m.same_agent_kind = !query.signals.agent_kind.empty() && e.signals.agent_kind == query.signals.agent_kind;
    m.same_cell = !query.cell.empty() && e.cell == query.cell;
    m.same_station = m.same_cell && !query.signals.station.empty() && e.signals.station == query.signals.station;
    m.score = m.text + category_weight * m.same_category + agent_kind_weight * m.same_agent_kind +
              station_weight * m.same_station + cell_weight * m.same_cell;
    if (m.score <= 0) continue;
    auto own = contingency_words(c);
    for (const auto& w : search_words(e.procedure.name)) own.push_back(w);
    for (const auto& w : words)
      if (std::find(own.begin(), own.end(), w) != own.end()) m.shared_words.push_back(w);
    m.entry = std::move(e);
    found.push_back(std::move(m));
  }
  std::stable_sort(found.begin(), found.end(), [](const Match& a, const Match& b) { return a.score > b.score; });
  if (found.size() > query.k) found.resize(query.k);
  return found;
}

}  // namespace mend::repository
