#include "support/base64.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace xilight::test {
namespace {

std::vector<unsigned char> bytes(const std::string& text) { return {text.begin(), text.end()}; }

// RFC 4648 section 10's vectors: every padding case.
TEST(Base64, EncodesTheRfcVectors) {
    EXPECT_EQ(base64_encode(bytes("")), "");
    EXPECT_EQ(base64_encode(bytes("f")), "Zg==");
    EXPECT_EQ(base64_encode(bytes("fo")), "Zm8=");
    EXPECT_EQ(base64_encode(bytes("foo")), "Zm9v");
    EXPECT_EQ(base64_encode(bytes("foob")), "Zm9vYg==");
    EXPECT_EQ(base64_encode(bytes("fooba")), "Zm9vYmE=");
    EXPECT_EQ(base64_encode(bytes("foobar")), "Zm9vYmFy");
}

TEST(Base64, DecodesWhatItEncodes) {
    std::vector<unsigned char> all;
    for (int i = 0; i < 256; ++i) all.push_back(static_cast<unsigned char>(i));
    for (std::size_t size = 0; size <= all.size(); size += 37) {
        const std::vector<unsigned char> part(all.begin(), all.begin() + std::ptrdiff_t(size));
        EXPECT_EQ(base64_decode(base64_encode(part)), part) << size << " bytes";
    }
    EXPECT_EQ(base64_decode("Zm9vYmE="), bytes("fooba"));
}

TEST(Base64, RefusesWhatIsNotBase64) {
    EXPECT_THROW(base64_decode("Zm9"), std::invalid_argument);
    EXPECT_THROW(base64_decode("Zm9*"), std::invalid_argument);
    EXPECT_THROW(base64_decode("Zg==Zm9v"), std::invalid_argument);
}

}
}
