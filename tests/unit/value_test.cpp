// The parsed-document tree's storage: the one-pointer list under Value, interned file names, and the two-pass
// reading that builds every container at its final size.
#include <mend/io/document.hpp>
#include <mend/model/compact_list.hpp>
#include <mend/model/value.hpp>

#include <gtest/gtest.h>

#include <string>

using namespace mend;
using model::CompactList;

TEST(CompactList, GrowsCopiesMovesAndShrinksLikeAVector) {
  CompactList<std::string> list;
  EXPECT_TRUE(list.empty());
  EXPECT_EQ(list.begin(), list.end());
  EXPECT_EQ(sizeof list, sizeof(void*)) << "one pointer wide";
  for (int i = 0; i < 1000; ++i) list.push_back("item number " + std::to_string(i) + " (long enough not to be short)");
  ASSERT_EQ(list.size(), 1000u);
  EXPECT_GE(list.capacity(), 1000u);
  EXPECT_EQ(list.front(), "item number 0 (long enough not to be short)");
  EXPECT_EQ(list.back(), "item number 999 (long enough not to be short)");
  EXPECT_THROW((void)list.at(1000), std::out_of_range);

  CompactList<std::string> copy = list;
  copy[0] = "changed";
  EXPECT_EQ(list[0], "item number 0 (long enough not to be short)") << "a copy is deep";
  CompactList<std::string> moved = std::move(copy);
  EXPECT_TRUE(copy.empty());  // NOLINT(bugprone-use-after-move): a moved-from list is empty
  EXPECT_EQ(moved[0], "changed");
  moved = list;
  EXPECT_EQ(moved.size(), 1000u);

  list.shrink_to_fit();
  EXPECT_EQ(list.capacity(), 1000u);
  std::size_t total = 0;
  for (const auto& s : list) total += s.size();
  EXPECT_GT(total, 40'000u);
  list.clear();
  EXPECT_TRUE(list.empty());
  list.shrink_to_fit();
  EXPECT_EQ(list.capacity(), 0u);
}

// The sizes the memory figures of docs/robustness.md rest on (x86-64, libstdc++).
TEST(CompactList, AValueAndAMarkStaySmall) {
  EXPECT_EQ(sizeof(model::Value), 64u);
  EXPECT_EQ(sizeof(model::SourceMark), 12u);
}

TEST(CompactList, HoldsTheTreeItIsPartOf) {
  model::Value root = model::sequence_value();
  for (int i = 0; i < 50; ++i) {
    model::Value map = model::map_value();
    model::put(map, "id", model::scalar_value("n" + std::to_string(i), false));
    model::put(map, "children", model::sequence_value());
    root.items.push_back(std::move(map));
  }
  const model::Value copy = root;
  ASSERT_EQ(copy.items.size(), 50u);
  EXPECT_EQ(copy.items[49].find("id")->text, "n49");
  EXPECT_EQ(copy.items[49].keys[1].name, "children");
}

TEST(FileName, EqualNamesShareOneEntry) {
  const model::FileName a(std::string("cells/a.yaml")), b("cells/a.yaml"), c("cells/b.yaml"), none;
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  EXPECT_TRUE(none.empty());
  EXPECT_EQ(none.str(), "");
  EXPECT_EQ(&a.str(), &b.str()) << "one copy of the name";
  EXPECT_LT(a, c);
  EXPECT_EQ(model::SourceMark({a, 3, 7}).str(), "cells/a.yaml:3:7");
}

// The reserved sizes come from the first pass; the tree must be the same whatever the shapes.
TEST(TwoPassReading, BuildsEveryShapeAtItsSize) {
  for (const auto& [text, syntax] :
       {std::pair<std::string, io::Syntax>{"a: [1, 2, {b: [], c: {}}]\nd:\n  - x\n  - {e: 1, f: [2, 3]}\n", io::Syntax::yaml},
        {R"({"a": [1, 2, {"b": [], "c": {}}], "d": ["x", {"e": 1, "f": [2, 3]}]})", io::Syntax::json}}) {
    auto doc = io::parse_document(text, syntax, "t");
    ASSERT_TRUE(doc) << doc.error().str();
    const model::Value& a = *doc->find("a");
    ASSERT_EQ(a.items.size(), 3u);
    EXPECT_EQ(a.items.capacity(), 3u) << "reserved exactly";
    EXPECT_EQ(a.items[2].keys.size(), 2u);
    EXPECT_TRUE(a.items[2].find("b")->items.empty());
    const model::Value& d = *doc->find("d");
    ASSERT_EQ(d.items.size(), 2u);
    EXPECT_EQ(d.items[1].find("f")->items[1].text, "3");
    EXPECT_EQ(doc->keys.capacity(), 2u);
  }
}
