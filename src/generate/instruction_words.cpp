#include "instruction_words.hpp"

#include <mend/procedure/validate.hpp>

#include <algorithm>
#include <cctype>
#include <map>

namespace mend::generate::detail {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

namespace {

bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }
bool is_word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '\''; }

}  // namespace

Tokens tokenize(std::string_view text) {
  Tokens out;
  std::size_t i = 0;
  auto punctuation = [&](char c) { out.push_back({std::string(1, c), std::string(1, c)}); };
  while (i < text.size()) {
    const char c = text[i];
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else if (is_digit(c)) {
      std::size_t j = i;
      while (j < text.size() && (is_digit(text[j]) || (text[j] == '.' && j + 1 < text.size() && is_digit(text[j + 1])))) ++j;
      out.push_back({std::string(text.substr(i, j - i)), std::string(text.substr(i, j - i)), true});
      i = j;
    } else if (is_word_char(c) && c != '-' && c != '\'') {
      std::size_t j = i;
      while (j < text.size() && is_word_char(text[j])) ++j;
      std::string word(text.substr(i, j - i));
      while (word.back() == '-' || word.back() == '\'') word.pop_back(), --j;
      out.push_back({word, lower(word)});
      i = j;
    } else {
      punctuation(c);
      ++i;
    }
  }
  return out;
}

std::string join(const Tokens& tokens, std::size_t from, std::size_t to) {
  std::string out;
  to = std::min(to, tokens.size());
  for (std::size_t i = from; i < to; ++i) {
    const bool tight = tokens[i].text == "," || tokens[i].text == ")" || (i > from && tokens[i - 1].text == "(");
    if (!out.empty() && !tight) out += ' ';
    out += tokens[i].text;
  }
  return out;
}

bool is(const Token& t, std::initializer_list<std::string_view> words) {
  return std::ranges::find(words, std::string_view(t.lower)) != words.end();
}

bool reads(const Tokens& t, std::size_t i, std::initializer_list<std::string_view> phrase) {
  if (i + phrase.size() > t.size()) return false;
  std::size_t k = i;
  for (auto w : phrase)
    if (t[k++].lower != w) return false;
  return true;
}

// ---- lemmas and stems ----

namespace {

const std::map<std::string, std::string, std::less<>>& irregular() {
  static const std::map<std::string, std::string, std::less<>> forms{
      {"is", "be"},        {"are", "be"},       {"was", "be"},      {"were", "be"},        {"been", "be"},
      {"has", "have"},     {"had", "have"},     {"does", "do"},     {"did", "do"},         {"done", "do"},
      {"goes", "go"},      {"went", "go"},      {"gone", "go"},     {"undoes", "undo"},    {"undid", "undo"},
      {"undone", "undo"},  {"redoes", "redo"},  {"redid", "redo"},  {"redone", "redo"},    {"took", "take"},
      {"taken", "take"},   {"brought", "bring"}, {"held", "hold"},  {"made", "make"},      {"got", "get"},
      {"left", "leave"},   {"ran", "run"},      {"gave", "give"},   {"given", "give"},     {"broke", "break"},
      {"broken", "break"}, {"came", "come"},    {"found", "find"},  {"stood", "stand"},    {"threw", "throw"},
      {"thrown", "throw"}, {"fed", "feed"},     {"sent", "send"},   {"stuck", "stick"},    {"hung", "hang"},
      {"tore", "tear"},    {"torn", "tear"},    {"wound", "wind"},  {"swept", "sweep"},    {"bent", "bend"},
      {"kept", "keep"},    {"caught", "catch"}, {"fell", "fall"},   {"ground", "grind"},   {"shook", "shake"},
      {"rebuilt", "rebuild"}, {"built", "build"}, {"tied", "tie"},  {"ties", "tie"},       {"dies", "die"},
      {"lies", "lie"}};
  return forms;
}

bool vowel(char c) { return c == 'a' || c == 'e' || c == 'i' || c == 'o' || c == 'u'; }

bool doubled_consonant(std::string_view w) {
  return w.size() >= 3 && w[w.size() - 1] == w[w.size() - 2] && !vowel(w.back()) && w.back() != 'l' && w.back() != 's' &&
         w.back() != 'z' && w.back() != 'f';
}

}  // namespace

std::string lemma(std::string_view written, const std::set<std::string>& known) {
  std::string word = lower(written);
  std::erase(word, '-');
  std::erase(word, '\'');
  if (auto it = irregular().find(word); it != irregular().end()) return it->second;
  auto listed = [&](const std::string& w) { return known.contains(w) || procedure::is_known_verb(w) || common_verbs().contains(w); };
  if (listed(word)) return word;
  auto ends = [&](std::string_view s) { return word.size() > s.size() + 1 && word.ends_with(s); };
  auto cut = [&](std::size_t n) { return word.substr(0, word.size() - n); };
  // -ed and -ing: the form the lists know, else the usual spelling rule.
  for (std::string_view suffix : {"ing", "ed"}) {
    if (!ends(suffix)) continue;
    const std::string base = cut(suffix.size());
    std::vector<std::string> options{base, base + "e"};
    if (doubled_consonant(base)) options.insert(options.begin(), base.substr(0, base.size() - 1));
    if (suffix == "ed" && base.ends_with("i")) options.insert(options.begin(), base.substr(0, base.size() - 1) + "y");
    for (const auto& o : options)
      if (listed(o)) return o;
    return doubled_consonant(base) ? base.substr(0, base.size() - 1) : base;
  }
  if (ends("ies")) return cut(3) + "y";
  for (std::string_view s : {"sses", "shes", "ches", "xes", "zes", "oes"})
    if (ends(s)) return cut(2);
  if (ends("s") && !ends("ss") && !ends("us") && !ends("is")) return cut(1);
  return word;
}

std::string stem(std::string_view written) {
  std::string word = lower(written);
  std::erase(word, '-');
  while (!word.empty() && std::isdigit(static_cast<unsigned char>(word.back()))) word.pop_back();
  if (auto it = irregular().find(word); it != irregular().end()) word = it->second;
  auto strip = [&](std::string_view s) {
    if (word.size() > s.size() + 2 && word.ends_with(s)) {
      word.resize(word.size() - s.size());
      return true;
    }
    return false;
  };
  if (!strip("ations") && !strip("ation") && !strip("ions") && !strip("ion") && !strip("ments") && !strip("ment") &&
      !strip("ings") && !strip("ing") && !strip("ed")) {
    if (word.ends_with("ies") && word.size() > 4) word = word.substr(0, word.size() - 3) + "y";
    else if (!word.ends_with("ss") && !word.ends_with("us")) strip("s");
  }
  if (word.size() > 3 && word.back() == 'e') word.pop_back();
  if (word.size() > 3 && word[word.size() - 1] == word[word.size() - 2] && !vowel(word.back())) word.pop_back();
  return word;
}

const std::set<std::string>& common_verbs() {
  static const std::set<std::string> verbs{
      "back",    "bend",     "blow",    "bolt",      "break",    "brush",    "check",    "clamp",    "clip",
      "complete", "continue", "cool",   "cover",     "cut",      "de-energize", "deburr", "disengage", "drain",
      "dry",     "empty",    "engage",  "file",      "finish",   "fit",      "flush",    "free",     "give",
      "grease",  "grind",    "halt",    "hammer",    "hand",     "have",     "heat",     "home",     "jog",
      "leave",   "let",      "level",   "look",      "lubricate", "mark",    "note",     "oil",      "pause",
      "peel",    "plug",     "power",   "prepare",   "pump",     "reclip",   "reconnect", "refasten", "refit",
      "rehome",  "relieve",  "remount", "reorient",  "reroute",  "reseat",   "resume",   "retighten", "retorque",
      "retract", "retreat",  "route",   "sand",      "seal",     "seat",     "send",     "set",      "shut",
      "slide",   "spray",    "stand",   "start",     "stay",     "step",     "stick",    "stop",     "straighten",
      "switch",  "take",     "tap",     "tape",      "tell",     "thread",   "tie",      "top",      "torque",
      "try",     "turn",     "unblock", "unbolt",    "unclamp",  "unclip",   "unjam",    "unplug",   "untangle",
      "use",     "vacuum",   "withdraw", "work",     "wrap"};
  return verbs;
}

bool is_determiner(const Token& t) {
  return is(t, {"the", "a", "an", "its", "their", "his", "her", "this", "that", "these", "those", "any", "all", "some", "each",
                "every", "both", "another"});
}

bool is_preposition(const Token& t) {
  return is(t, {"from", "to", "with", "for", "at", "on", "in", "into", "onto", "of", "by", "under", "near", "using", "towards",
                "toward", "through", "around", "until", "till", "so", "without", "behind", "against", "inside", "onto", "via",
                "across", "along", "past", "before", "after", "while", "if", "when", "once", "unless"});
}

bool is_particle(const Token& t) {
  return is(t, {"away", "back", "up", "down", "out", "off", "aside", "over", "clear", "in", "on", "apart", "together", "loose"});
}

bool is_pronoun(const Token& t) { return is(t, {"it", "them", "him", "her", "they", "he", "she", "one", "ones"}); }

bool is_adverb(const Token& t) {
  if (t.lower.size() > 3 && t.lower.ends_with("ly") && !is(t, {"apply", "reply", "supply", "fly", "rely", "only"})) return true;
  return is(t, {"then", "again", "also", "now", "first", "just", "still", "next", "too", "once", "immediately", "right",
                "afterwards", "finally", "last", "soon", "instead", "manually", "further"});
}

bool names_side(const Tokens& t, std::size_t i) {
  return i < t.size() && t[i].lower == "right" && !(i + 1 < t.size() && is(t[i + 1], {"away", "now", "there", "here", "after"}));
}

bool inflected(const Token& t, const std::set<std::string>& verbs) {
  return t.lower.size() > 1 && t.lower.back() == 's' && lemma(t.lower, verbs) != t.lower;
}

bool verb_like(const Tokens& t, std::size_t i, const std::set<std::string>& verbs) {
  if (i >= t.size()) return false;
  const Token& w = t[i];
  if (w.number || w.lower.empty() || !std::isalpha(static_cast<unsigned char>(w.lower[0]))) return false;
  if (is_determiner(w) || is_preposition(w) || is_pronoun(w) || is(w, {"and", "or", "not"})) return false;
  if (is(w, {"is", "are", "was", "has", "goes", "will", "should", "must", "can", "may", "shall", "needs"})) return true;
  const std::string base = lemma(w.lower, verbs);
  if (verbs.contains(base) || procedure::is_known_verb(base) || common_verbs().contains(base)) return true;
  if (!inflected(w, verbs)) return false;
  if (i + 1 == t.size()) return true;
  const Token& next = t[i + 1];
  return is_determiner(next) || is_pronoun(next) || is_particle(next) || next.text == "(" || next.text == "," ||
         is_preposition(next);
}

// ---- durations ----

namespace {

std::optional<double> unit_seconds(const Token& t) {
  if (is(t, {"s", "sec", "secs", "second", "seconds"})) return 1.0;
  if (is(t, {"ms", "millisecond", "milliseconds"})) return 0.001;
  if (is(t, {"min", "mins", "minute", "minutes"})) return 60.0;
  if (is(t, {"h", "hr", "hrs", "hour", "hours"})) return 3600.0;
  return std::nullopt;
}

std::optional<double> number_word(std::string_view w) {
  static const std::map<std::string, double, std::less<>> numbers{
      {"one", 1},     {"two", 2},        {"three", 3},     {"four", 4},     {"five", 5},     {"six", 6},
      {"seven", 7},   {"eight", 8},      {"nine", 9},      {"ten", 10},     {"eleven", 11},  {"twelve", 12},
      {"thirteen", 13}, {"fourteen", 14}, {"fifteen", 15}, {"sixteen", 16}, {"seventeen", 17}, {"eighteen", 18},
      {"nineteen", 19}, {"twenty", 20},   {"thirty", 30},  {"forty", 40},   {"fifty", 50},   {"sixty", 60},
      {"seventy", 70}, {"eighty", 80},    {"ninety", 90},  {"hundred", 100}};
  if (auto it = numbers.find(w); it != numbers.end()) return it->second;
  if (auto dash = w.find('-'); dash != std::string_view::npos) {  // twenty-five
    auto tens = number_word(w.substr(0, dash)), ones = number_word(w.substr(dash + 1));
    if (tens && ones && *tens >= 20 && *ones < 10) return *tens + *ones;
  }
  return std::nullopt;
}

// A quantity at i ("10", "ten", "10-15", "a", "half an", "a quarter of an", "one and a half", "a couple of", "a few"): its value, its end, and
// whether it was a range.
struct Quantity {
  double value = 0;
  std::size_t end = 0;
  bool range = false;
};

std::optional<Quantity> quantity(const Tokens& t, std::size_t i) {
  if (i >= t.size()) return std::nullopt;
  auto value = [&](std::size_t k) -> std::optional<double> {
    if (k >= t.size()) return std::nullopt;
    if (t[k].number) return std::stod(t[k].text);
    return number_word(t[k].lower);
  };
  if (auto v = value(i)) {
    if (reads(t, i + 1, {"and", "a", "half"})) return Quantity{*v + 0.5, i + 4};  // "one and a half hours"
    if (reads(t, i + 1, {"quarters", "of", "an"}) || reads(t, i + 1, {"quarters", "of", "a"})) return Quantity{*v / 4, i + 4};
    if (i + 2 < t.size() && is(t[i + 1], {"-", "to", "or"}))
      if (auto w = value(i + 2); w && *w > *v) return Quantity{(*v + *w) / 2, i + 3, true};
    return Quantity{*v, i + 1};
  }
  if (reads(t, i, {"a", "couple", "of"})) return Quantity{2, i + 3};
  if (reads(t, i, {"a", "few"})) return Quantity{3, i + 2};
  if (reads(t, i, {"half", "a"}) || reads(t, i, {"half", "an"})) return Quantity{0.5, i + 2};
  if (reads(t, i, {"a", "quarter", "of", "an"}) || reads(t, i, {"a", "quarter", "of", "a"})) return Quantity{0.25, i + 4};
  if (is(t[i], {"a", "an"})) return Quantity{1, i + 1};
  return std::nullopt;
}

}  // namespace

std::vector<Duration> find_durations(const Tokens& t, std::optional<std::size_t>& count_at) {
  std::vector<Duration> out;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (is(t[i], {"twice", "thrice", "repeatedly"}) && !count_at) count_at = i;
    auto q = quantity(t, i);
    if (!q) continue;
    auto unit = q->end < t.size() ? unit_seconds(t[q->end]) : std::nullopt;
    // "a second" is a duration only where nothing follows it ("the second robot", "a second arm" are not).
    if (unit && !t[i].number && !number_word(t[i].lower) && q->end + 1 < t.size() && t[q->end + 1].text != "," &&
        t[q->end + 1].text != ")" && !is_preposition(t[q->end + 1]) && !is(t[q->end + 1], {"and", "or", "then"}))
      unit.reset();
    if (!unit) {
      if (t[i].number && q->end < t.size() && is(t[q->end], {"times", "x"}) && !count_at) count_at = i;
      continue;
    }
    Duration d{i, q->end + 1, q->value * *unit, q->range};
    // "an hour and a half": half the unit more.
    if (reads(t, d.to, {"and", "a", "half"})) d.seconds += *unit / 2, d.to += 3;
    // "1 min 30 s", "2 minutes and 30 seconds": a smaller unit right after adds to it.
    std::size_t next = d.to + (d.to < t.size() && is(t[d.to], {"and"}) ? 1 : 0);
    if (auto more = quantity(t, next); more && t[next].number && more->end < t.size())
      if (auto small = unit_seconds(t[more->end]); small && *small < *unit) {
        d.seconds += more->value * *small;
        d.to = more->end + 1;
      }
    while (d.from > 0 && (t[d.from - 1].text == "(" || t[d.from - 1].text == "~" ||
                          is(t[d.from - 1], {"for", "in", "about", "approximately", "approx", "roughly", "around", "takes",
                                             "taking", "take", "within", "lasting", "of", "which", "some", "circa", "ca",
                                             "another", "nearly", "almost", "maybe", "perhaps", "at", "most", "least", "next",
                                             "first", "last"}) ||
                          (t[d.from - 1].lower == "the" && is(t[d.from], {"next", "first", "last"}))))
      --d.from;
    if (d.to < t.size() && t[d.to].text == ")") ++d.to;
    else if (d.to < t.size() && is(t[d.to], {"each", "apiece", "or", "so"})) ++d.to;
    out.push_back(d);
    i = d.to - 1;
  }
  return out;
}

}  // namespace mend::generate::detail
