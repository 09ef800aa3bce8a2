// UTF-8 checks for text that becomes column names and JSON keys.

#include "privmap/foundation/utf8_text.hpp"

#include <gtest/gtest.h>

namespace privmap {
namespace {

TEST(Utf8Text, AcceptsWellFormedTextOfEveryLength) {
  EXPECT_EQ(firstInvalidUtf8(""), std::nullopt);
  EXPECT_EQ(firstInvalidUtf8("alice"), std::nullopt);
  EXPECT_EQ(firstInvalidUtf8("caf\xc3\xa9"), std::nullopt);       // é, 2 bytes
  EXPECT_EQ(firstInvalidUtf8("\xe2\x82\xac"), std::nullopt);      // €, 3 bytes
  EXPECT_EQ(firstInvalidUtf8("\xf0\x9f\x98\x80"), std::nullopt);  // 😀, 4 bytes
  EXPECT_EQ(firstInvalidUtf8("\xf4\x8f\xbf\xbf"), std::nullopt);  // U+10FFFF
  EXPECT_EQ(firstInvalidUtf8("\xed\x9f\xbf"), std::nullopt);      // U+D7FF, below surrogates
}

TEST(Utf8Text, FindsTheFirstBadByte) {
  EXPECT_EQ(firstInvalidUtf8("caf\xe9"), 3u);  // Latin-1 é
  EXPECT_EQ(firstInvalidUtf8("ab\xff"), 2u);
  EXPECT_EQ(firstInvalidUtf8("\x80"), 0u);              // a lone continuation byte
  EXPECT_EQ(firstInvalidUtf8("x\xc3"), 1u);             // truncated sequence
  EXPECT_EQ(firstInvalidUtf8("\xc0\xaf"), 0u);          // overlong '/'
  EXPECT_EQ(firstInvalidUtf8("\xe0\x80\xaf"), 0u);      // overlong, 3 bytes
  EXPECT_EQ(firstInvalidUtf8("\xed\xa0\x80"), 0u);      // surrogate U+D800
  EXPECT_EQ(firstInvalidUtf8("\xf4\x90\x80\x80"), 0u);  // above U+10FFFF
  EXPECT_EQ(firstInvalidUtf8("\xc3\xa9\xe2\x82"), 2u);  // good, then truncated
}

TEST(Utf8Text, ProblemsSayTheByteAndOffset) {
  EXPECT_EQ(utf8Problem("fine"), "");
  EXPECT_NE(utf8Problem("caf\xe9").find("byte 0xe9 at offset 3"), std::string::npos);
}

TEST(Utf8Text, NamesMustBeVisibleAndDistinct) {
  EXPECT_EQ(nameProblem("alice"), "");
  EXPECT_EQ(nameProblem("caf\xc3\xa9, table 2"), "");
  EXPECT_EQ(nameProblem(""), "is empty");
  EXPECT_NE(nameProblem("caf\xe9").find("not valid UTF-8"), std::string::npos);
  EXPECT_NE(nameProblem("a\tb").find("control character U+0009 at offset 1"), std::string::npos);
  EXPECT_NE(nameProblem("a\nb").find("U+000A"), std::string::npos);
  EXPECT_NE(nameProblem(std::string("a\0b", 3)).find("U+0000"), std::string::npos);
  EXPECT_NE(nameProblem("a\x7f").find("U+007F"), std::string::npos);
  EXPECT_NE(nameProblem("a\xc2\x85").find("U+0085"), std::string::npos);  // C1 next line
  EXPECT_EQ(nameProblem("\xc2\xa0x"), "");                                // U+00A0 is printable
}

}  // namespace
}  // namespace privmap
