// The fuzzer's mutations do what mutator.hpp says, deterministically.
#include "mutator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <sstream>
#include <vector>

namespace capkit::fuzz {
namespace {

const std::string kText = "name: link2\nmass: 1.5\ncom: [0, -0.25, 3e-2]\nrange: [-1, 1]\n";

std::vector<std::string> lines(const std::string& t) {
  std::vector<std::string> out;
  std::istringstream in(t);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(FuzzMutator, IsDeterministicForASeed) {
  Mutator a(7), b(7), c(8);
  std::vector<std::string> from_a, from_b, from_c;
  for (int i = 0; i < 50; ++i) {
    from_a.push_back(a.mutate(kText));
    from_b.push_back(b.mutate(kText));
    from_c.push_back(c.mutate(kText));
  }
  EXPECT_EQ(from_a, from_b);
  EXPECT_NE(from_a, from_c);
}

TEST(FuzzMutator, EachKindChangesWhatItSays) {
  Mutator m(3);
  for (int trial = 0; trial < 200; ++trial) {
    const std::string flipped = m.apply(Mutation::bit_flip, kText);
    ASSERT_EQ(flipped.size(), kText.size());
    long differing = 0;
    for (std::size_t i = 0; i < kText.size(); ++i) differing += flipped[i] != kText[i];
    EXPECT_LE(differing, 1);

    const std::string cut = m.apply(Mutation::truncate, kText);
    EXPECT_LT(cut.size(), kText.size());
    EXPECT_EQ(kText.compare(0, cut.size(), cut), 0);

    const auto original = lines(kText);
    const auto fewer = lines(m.apply(Mutation::delete_lines, kText));
    EXPECT_LT(fewer.size(), original.size());
    for (const std::string& l : fewer) EXPECT_NE(std::find(original.begin(), original.end(), l), original.end());

    auto more = lines(m.apply(Mutation::duplicate_line, kText));
    EXPECT_EQ(more.size(), original.size() + 1);

    auto swapped = lines(m.apply(Mutation::swap_lines, kText)), sorted = original;
    std::sort(swapped.begin(), swapped.end());
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(swapped, sorted);

    const std::string spliced = m.apply(Mutation::splice, kText);
    EXPECT_GT(spliced.size(), kText.size());
    EXPECT_LE(spliced.size(), 2 * kText.size());
  }
}

TEST(FuzzMutator, NumbersAreReplacedButNotDigitsInNames) {
  Mutator m(11);
  bool saw_nan = false, saw_negation = false;
  for (int trial = 0; trial < 400; ++trial) {
    const std::string t = m.apply(Mutation::number, kText);
    EXPECT_EQ(t.rfind("name: link2\n", 0), 0u) << t;  // "2" in "link2" is not a number
    saw_nan |= t.find("nan") != std::string::npos || t.find("NaN") != std::string::npos;
    saw_negation |= t.find("mass: -1.5") != std::string::npos || t.find("-3e-2") != std::string::npos;
  }
  EXPECT_TRUE(saw_nan);
  EXPECT_TRUE(saw_negation);
  EXPECT_EQ(m.apply(Mutation::number, "no numbers here"), "no numbers here");
}

// An element is removed or repeated whole: its start tag to its own end tag (a same-named element
// nested inside does not end it), or an empty element; text without elements is left alone.
TEST(FuzzMutator, ElementsAreDeletedAndDuplicatedWhole) {
  const std::string xml = "<?xml version=\"1.0\"?>\n<a n=\"1\">\n <b/>\n <c>\n  <c>x</c>\n </c>\n</a>\n";
  const std::vector<std::string> elements = {
      "<a n=\"1\">\n <b/>\n <c>\n  <c>x</c>\n </c>\n</a>", "<b/>", "<c>\n  <c>x</c>\n </c>", "<c>x</c>"};
  std::set<std::string> deleted, duplicated;
  for (const std::string& e : elements) {
    const std::size_t at = xml.find(e);
    deleted.insert(std::string(xml).erase(at, e.size()));
    duplicated.insert(std::string(xml).insert(at + e.size(), e));
  }
  Mutator m(5);
  std::set<std::string> seen_deleted, seen_duplicated;
  for (int trial = 0; trial < 200; ++trial) {
    const std::string d = m.apply(Mutation::delete_element, xml);
    EXPECT_EQ(deleted.count(d), 1u) << d;
    seen_deleted.insert(d);
    const std::string u = m.apply(Mutation::duplicate_element, xml);
    EXPECT_EQ(duplicated.count(u), 1u) << u;
    seen_duplicated.insert(u);
  }
  EXPECT_EQ(seen_deleted, deleted);
  EXPECT_EQ(seen_duplicated, duplicated);
  EXPECT_EQ(m.apply(Mutation::delete_element, kText), kText);
  EXPECT_EQ(m.apply(Mutation::duplicate_element, "<unterminated>text"), "<unterminated>text");
}

}  // namespace
}  // namespace capkit::fuzz
