#pragma once
// The instruction reader's words: tokens, lemmas (verb forms to their base: "undoes" -> undo, "re-homes" ->
// rehome, "stopped" -> stop, "routing" -> route), stems for matching words against task ids ("routing",
// "route" -> rout; "connection" -> connect), and durations written any common way ("(10 s)", "about ten
// minutes", "a couple of minutes", "1 min 30 s", "10-15 s"), told apart from other measures ("25 Nm", "3 mm").
#include <initializer_list>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace mend::generate::detail {

struct Token {
  std::string text;   // as written
  std::string lower;  // for matching
  bool number = false;
};
using Tokens = std::vector<Token>;

[[nodiscard]] std::string lower(std::string_view s);
// Words, numbers (a unit glued to a number is its own word: "10s" -> 10, s) and punctuation marks.
[[nodiscard]] Tokens tokenize(std::string_view text);
// The tokens from..to as text again ("r1 moves away (10 s)").
[[nodiscard]] std::string join(const Tokens& tokens, std::size_t from = 0, std::size_t to = std::string::npos);
[[nodiscard]] bool is(const Token& t, std::initializer_list<std::string_view> words);
// Whether the words starting at i read `phrase` ("at the same time").
[[nodiscard]] bool reads(const Tokens& t, std::size_t i, std::initializer_list<std::string_view> phrase);

// The base form of a verb as written ("undoes" -> undo, "re-torques" -> retorque, "placed" -> place).
// `known` holds the verbs the -ed/-ing forms are checked against ("routing" -> route, not rout).
[[nodiscard]] std::string lemma(std::string_view word, const std::set<std::string>& known);
// What a word is compared by when matching tasks: its lemma without endings (-s, -ing, -ion, -ed, -ment,
// final e, doubled last consonant, trailing digits): "routing" and "route" -> rout, "screw1" -> screw.
[[nodiscard]] std::string stem(std::string_view word);

// Verbs commonly used in recoveries besides the validator's assembly verbs: they tell a verb where a
// clause may start ("and lifts it off"); any other verb is read too where the grammar says a verb stands.
[[nodiscard]] const std::set<std::string>& common_verbs();
[[nodiscard]] bool is_determiner(const Token& t);
[[nodiscard]] bool is_preposition(const Token& t);
[[nodiscard]] bool is_particle(const Token& t);
[[nodiscard]] bool is_pronoun(const Token& t);  // it, them, him, her, they, he, she
[[nodiscard]] bool is_adverb(const Token& t);   // -ly words and then, again, also, ... (skipped before a verb)
// Whether the adverb-looking word at i names a side ("the right shock"), not a moment ("right away", "right now").
[[nodiscard]] bool names_side(const Tokens& t, std::size_t i);
// Whether the word at i can be the verb that starts a clause: a listed verb (the validator's, the common ones,
// `verbs`) or any word in the third person (-s) followed by what a verb takes ("unbolts the", "lifts it").
[[nodiscard]] bool verb_like(const Tokens& t, std::size_t i, const std::set<std::string>& verbs);
// Whether the word is written in the third person of a verb ("lifts", "undoes"), not its base form.
[[nodiscard]] bool inflected(const Token& t, const std::set<std::string>& verbs);

// One duration in the tokens: where it starts and ends (with "for", "about", "(", ... around it) and its
// seconds. `range` is set when it was written as a range ("10-15 s"), whose middle is taken.
struct Duration {
  std::size_t from = 0, to = 0;
  double seconds = 0;
  bool range = false;
};
// Every duration, in order; `count_at` gets where the first count of repetitions is ("3 times", "twice"): it
// cannot be read. Other measures ("25 Nm") are neither.
[[nodiscard]] std::vector<Duration> find_durations(const Tokens& t, std::optional<std::size_t>& count_at);

}  // namespace mend::generate::detail
