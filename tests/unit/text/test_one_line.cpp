// one_line: what every xilight message passes through on its way to stderr.
#include "text/one_line.hpp"

#include <gtest/gtest.h>

namespace xilight::text {
namespace {

using namespace std::string_literals;

TEST(OneLine, ValidUtf8PassesUnchanged) {
    EXPECT_EQ(one_line("plain ascii: a.gltf"), "plain ascii: a.gltf");
    EXPECT_EQ(one_line("sc\u00e8ne \u2013 \u5149 \U0001F4A1.gltf"), "sc\u00e8ne \u2013 \u5149 \U0001F4A1.gltf");
    EXPECT_EQ(one_line("\xed\x9f\xbf \xf4\x8f\xbf\xbf"), "\xed\x9f\xbf \xf4\x8f\xbf\xbf");  // U+D7FF, U+10FFFF
}

TEST(OneLine, ControlCharactersAreEscaped) {
    EXPECT_EQ(one_line("a\nb"), "a\\nb");
    EXPECT_EQ(one_line("a\tb\x1b[31m\x7f"), "a\\x09b\\x1b[31m\\x7f");
    EXPECT_EQ(one_line("nul\0here"s), "nul\\x00here");
    EXPECT_EQ(one_line("c1 \xc2\x9b csi"), "c1 \\xc2\\x9b csi");  // U+009B, a CSI to some terminals
    EXPECT_EQ(one_line("nbsp \xc2\xa0"), "nbsp \xc2\xa0");         // U+00A0 is not a control
}

TEST(OneLine, BytesOutsideWellFormedUtf8AreEscapedOneByOne) {
    EXPECT_EQ(one_line("bad\xff\xfe.gltf"), "bad\\xff\\xfe.gltf");
    EXPECT_EQ(one_line("latin-1 sc\xe8ne"), "latin-1 sc\\xe8ne");            // a lead byte without its continuation
    EXPECT_EQ(one_line("cut \xe2\x82"), "cut \\xe2\\x82");                    // a sequence cut at the end
    EXPECT_EQ(one_line("lone \x80 cont"), "lone \\x80 cont");
    EXPECT_EQ(one_line("overlong \xc0\xaf \xe0\x80\xaf"), "overlong \\xc0\\xaf \\xe0\\x80\\xaf");
    EXPECT_EQ(one_line("surrogate \xed\xa0\x80"), "surrogate \\xed\\xa0\\x80");
    EXPECT_EQ(one_line("past U+10FFFF \xf4\x90\x80\x80 \xf5"), "past U+10FFFF \\xf4\\x90\\x80\\x80 \\xf5");
    // After a bad byte the next well-formed sequence is kept.
    EXPECT_EQ(one_line("\xe2\xe2\x82\xac"), "\\xe2\xe2\x82\xac");
}

}  // namespace
}  // namespace xilight::text
