#include "instruction_tasks.hpp"

#include "cell_roles.hpp"

#include <algorithm>

namespace mend::generate::detail {

std::optional<model::NodeId> task_by_id(const model::Cell& cell, const Token& token) {
  if (auto id = cell.find_node(token.text); id && cell.node(*id).kind == model::NodeKind::atomic) return id;
  for (auto task : cell.atomic_tasks())
    if (lower(cell.node(task).name) == token.lower) return task;
  return std::nullopt;
}

namespace {

bool is_position(const std::string& w) {
  return w == "front" || w == "rear" || w == "back" || w == "left" || w == "right" || w == "upper" || w == "lower" ||
         w == "top" || w == "bottom";
}

// The words of a phrase that can name a task: not little words, pronouns, numbers or "task"/"work".
std::vector<std::string> content_words(const Tokens& phrase) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < phrase.size(); ++i) {
    const Token& t = phrase[i];
    if (t.number || t.lower.empty() || !std::isalpha(static_cast<unsigned char>(t.lower[0]))) continue;
    if (is_determiner(t) || is_preposition(t) || is_pronoun(t) || (is_adverb(t) && !names_side(phrase, i))) continue;
    if (is(t, {"and", "or", "task", "tasks", "work", "job", "jobs", "step", "operation", "duty", "duties", "new", "old", "spare"}))
      continue;
    out.push_back(lower(t.text));
  }
  return out;
}

}  // namespace

std::vector<TaskFit> rank_tasks(const model::Cell& cell, const Tokens& phrase) {
  const auto said = content_words(phrase);
  std::vector<std::string> said_stems;
  for (const auto& w : said) said_stems.push_back(stem(w));
  std::vector<TaskFit> out;
  if (said.empty()) return out;
  for (auto task : cell.atomic_tasks()) {
    const auto id_words = words(cell.node(task).name);
    if (id_words.empty()) continue;
    double matched = 0;
    std::vector<bool> used(said.size(), false);
    for (const auto& w : id_words) {
      const std::string s = stem(w);
      bool found = false;
      for (std::size_t k = 0; k < said.size() && !found; ++k)
        if (said_stems[k] == s) used[k] = found = true;
      if (found) {
        matched += 1;
        continue;
      }
      if (w.size() != 2) continue;
      for (std::size_t k = 0; k + 1 < said.size() && !found; ++k)  // initials: "front left" = fl
        if (said[k][0] == w[0] && said[k + 1][0] == w[1] && is_position(said[k]) && is_position(said[k + 1]))
          used[k] = used[k + 1] = found = true;
      if (found) {
        matched += 1;
        continue;
      }
      // One of the two, half: "rear" fits rl and rr (front and rear come first), "left" fits fl and rl.
      for (std::size_t k = 0; k < said.size() && !found; ++k) {
        const bool side = said[k] == "left" || said[k] == "right";
        if (is_position(said[k]) && said[k][0] == w[side ? 1 : 0]) used[k] = found = true;
      }
      if (found) matched += 0.5;
    }
    if (matched == 0) continue;
    const double said_used = static_cast<double>(std::ranges::count(used, true));
    const double all = static_cast<double>(id_words.size() + said.size()) - said_used;
    out.push_back({task, matched / all});
  }
  std::ranges::stable_sort(out, [](const TaskFit& a, const TaskFit& b) { return a.score > b.score; });
  return out;
}

std::size_t tied_best(const std::vector<TaskFit>& ranked) {
  std::size_t n = 0;
  while (n < ranked.size() && ranked[n].score > ranked.front().score - 1e-9) ++n;
  return n;
}

}  // namespace mend::generate::detail
