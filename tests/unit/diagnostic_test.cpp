// Messages stay short and readable whatever the input: excerpts of quoted input, repeated findings counted.
#include <mend/model/diagnostic.hpp>

#include <gtest/gtest.h>

using namespace mend::model;

TEST(Excerpt, KeepsShortTextAndCutsLongTextWithItsSize) {
  EXPECT_EQ(excerpt("arm1"), "arm1");
  const std::string huge(10u << 20, 'x');
  const std::string cut = excerpt(huge);
  EXPECT_EQ(cut, std::string(60, 'x') + "... (10485760 bytes)");
  EXPECT_EQ(excerpt("abcdef", 3), "abc... (6 bytes)");
}

TEST(Excerpt, EscapesControlBytesAndNeverSplitsACharacter) {
  EXPECT_EQ(excerpt(std::string("a\0b\nc\td\x1b", 8)), "a\\0b\\nc\\td\\x1b");
  EXPECT_EQ(excerpt("caf\xe9!"), "caf\\xe9!");  // not UTF-8: the byte is shown, not passed on
  // "ééé" is 6 bytes; a cut at 3 keeps one whole character.
  EXPECT_EQ(excerpt("\xc3\xa9\xc3\xa9\xc3\xa9", 3), "\xc3\xa9... (6 bytes)");
}

TEST(Diagnostic, IsOneLineWhateverItsMessageHolds) {
  Diagnostic d{Severity::error, "yaml-syntax", "bad byte\nhere: " + std::string(5000, 'v'), {"c.yaml", 3, 4}};
  const std::string line = d.str();
  EXPECT_EQ(line.find('\n'), std::string::npos) << line;
  EXPECT_LT(line.size(), 1100u);
  EXPECT_EQ(line.rfind("c.yaml:3:4: error: bad byte\\nhere: vvv", 0), 0u) << line;
}

TEST(Diagnostics, SummarisedCountsFindingsThatSayTheSame) {
  Diagnostics all;
  for (int i = 0; i < 11106; ++i)
    all.error("duplicate-id", "node id 'screw' is used twice", {"htn.yaml", 7 + i, 3}, "root/screw", "rename it");
  all.warning("unknown-key", "unknown key 'colour'", {"htn.yaml", 2, 1});
  const Diagnostics shown = all.summarised();
  ASSERT_EQ(shown.items.size(), 2u);
  EXPECT_EQ(shown.items[0].count, 11106u);
  EXPECT_EQ(shown.items[0].mark.line, 7);  // the first place is kept
  EXPECT_EQ(shown.error_count(), 11106u);
  EXPECT_EQ(shown.warning_count(), 1u);
  EXPECT_EQ(all.str(),
            "htn.yaml:7:3: error: node id 'screw' is used twice (11106 times) [at root/screw] (fix: rename it) "
            "[duplicate-id]\n"
            "htn.yaml:2:1: warning: unknown key 'colour' [unknown-key]\n");
}

TEST(Diagnostics, SummarisedListsAFewOfEachCodeAndCountsTheRest) {
  Diagnostics all;
  for (int i = 0; i < 130; ++i) all.error("unknown-task", "no task 't" + std::to_string(i) + "'", {"s.csv", i + 2, 1});
  const Diagnostics shown = all.summarised(50);
  ASSERT_EQ(shown.items.size(), 51u);
  EXPECT_EQ(shown.items[49].message, "no task 't49'");
  EXPECT_EQ(shown.items[50].count, 80u);
  EXPECT_EQ(shown.items[50].str(), "error: further findings of this kind, not listed one by one (80 times) [unknown-task]");
  EXPECT_EQ(shown.error_count(), all.error_count());
}
