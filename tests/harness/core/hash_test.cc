#include "harness/core/hash.h"

#include <gtest/gtest.h>

namespace solobench::core {
namespace {

TEST(Fnv1a, MatchesThePublishedOffsetBasisAndVector) {
  EXPECT_EQ(Fnv1a(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(Fnv1a("a"), 0xaf63dc4c8601ec8cULL);  // the FNV-1a 64-bit test vector for "a"
}

TEST(HashHex, PinnedValuesKeepStoredResultsFindable) {
  // from a separate transcription of the algorithm; changing these orphans every results store
  EXPECT_EQ(HashHex(""), "cbf29ce4842223256bc0810cc751a61b");
  EXPECT_EQ(HashHex("abc"), "e71fa2190541574b6c9e2a6bc72d1e10");
  EXPECT_EQ(HashHex(std::string(1, '\0')), "af63bd4c8601b7df81a32d4e24e53ab8");
}

TEST(HashHex, EveryByteCounts) {
  EXPECT_NE(HashHex("abc"), HashHex("abd"));
  EXPECT_NE(HashHex("ab"), HashHex(std::string("ab\0", 3)));
  EXPECT_EQ(HashHex("abc").size(), 32u);
}

}  // namespace
}  // namespace solobench::core
