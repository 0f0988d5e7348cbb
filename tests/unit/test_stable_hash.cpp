// The stable hash files hold (roadmap fingerprints): pinned to the published FNV-1a 64-bit test vectors, so a
// change of algorithm, constants or byte order fails here before it makes every saved file unreadable.
#include <gtest/gtest.h>

#include <string>

#include "core/stable_hash.hpp"

using namespace porter;

TEST(StableHash, MatchesTheFnv1a64TestVectors) {
  EXPECT_EQ(stableHash64(""), 0xcbf29ce484222325ull);  // the offset basis
  EXPECT_EQ(stableHash64("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(stableHash64("foobar"), 0x85944171f73967e8ull);
}

TEST(StableHash, HexIsSixteenLowerCaseDigitsMostSignificantFirst) {
  EXPECT_EQ(stableHashHex(""), "cbf29ce484222325");
  EXPECT_EQ(stableHashHex("a"), "af63dc4c8601ec8c");
  EXPECT_EQ(stableHashHex("foobar"), "85944171f73967e8");
}

TEST(StableHash, EveryByteCounts) {
  // Bytes, not characters: a NUL and a high byte are hashed like any other, and order matters.
  EXPECT_NE(stableHash64(std::string("a\0", 2)), stableHash64("a"));
  EXPECT_NE(stableHash64("ab"), stableHash64("ba"));
  EXPECT_NE(stableHash64("\xff"), stableHash64("\x7f"));
}
