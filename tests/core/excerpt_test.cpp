// Excerpts of input in error lines: printable text unchanged, other bytes escaped, length capped.
#include "furrow/core/excerpt.hpp"

#include <gtest/gtest.h>

#include <string>

namespace furrow {
namespace {

TEST(Excerpt, KeepsShortPrintableText) {
  EXPECT_EQ(Excerpt("VERTEX_XY"), "VERTEX_XY");
  EXPECT_EQ(Excerpt(""), "");
}

TEST(Excerpt, EscapesBytesOutsidePrintableAscii) {
  EXPECT_EQ(Excerpt(std::string("a\x1b[31mb\xff\x00z", 10)), "a\\x1b[31mb\\xff\\x00z");
  EXPECT_EQ(Excerpt("tab\there\\"), "tab\\x09here\\\\");
}

TEST(Excerpt, CapsTheLengthAndMarksTheCut) {
  const std::string long_text(1000, 'x');
  EXPECT_EQ(Excerpt(long_text), std::string(kExcerptChars, 'x') + "...");
  EXPECT_EQ(Excerpt(std::string(kExcerptChars, 'y')), std::string(kExcerptChars, 'y'));
  // An escape is never cut in half.
  const std::string shown = Excerpt(std::string(200, '\x01'));
  EXPECT_LE(shown.size(), kExcerptChars + 3);
  EXPECT_EQ(shown.substr(shown.size() - 7), "\\x01...");
}

}  // namespace
}  // namespace furrow
