// The cache keys' hash against the published FNV-1a 64-bit test vectors (Fowler, Noll, Vo:
// the reference implementation's test suite), and fed in pieces against fed at once.
#include <gtest/gtest.h>

#include "io/fnv1a_hash.hpp"

namespace {

std::uint64_t hash_of(std::string_view s) {
  gp::io::Fnv1aHash h;
  h.add(s);
  return h.value();
}

TEST(Fnv1aHash, MatchesThePublishedTestVectors) {
  EXPECT_EQ(hash_of(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(hash_of("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(hash_of("foobar"), 0x85944171f73967e8ULL);
}

TEST(Fnv1aHash, FedInPiecesEqualsFedAtOnce) {
  const std::string text = "packing/3 cells=16 remove=200 seed=7";
  gp::io::Fnv1aHash pieces;
  pieces.add(text.substr(0, 5));
  pieces.add("");
  pieces.add(text.substr(5));
  EXPECT_EQ(pieces.value(), hash_of(text));
}

}  // namespace
