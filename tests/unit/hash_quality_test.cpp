// The hash measures of noisegen analyze --hashes and the stream it writes
// for dieharder, against known answers: x^2 mod 61 takes 31 values, uses the
// eight corner gradients 9, 10, 8, 4, 4, 8, 10, 8 times over one period
// (issue 18), and the stream is the hashes' leading digits in render order.
#include <gtest/gtest.h>

#include <cstdint>
#include <set>
#include <vector>

#include "analyze/hash_quality.h"
#include "analyze/hash_stream.h"
#include "ref/reference.h"
#include "variant/registry.h"

namespace noisegen::analyze {
namespace {

TEST(HashQuality, DigitsAreWhatTheRangeFills) {
  for (const HashInfo& hash : hashes()) {
    const int digits = hashDigits(hash.value);
    EXPECT_LE(std::uint64_t{1} << digits, hash.range) << hash.name;
    EXPECT_GT(std::uint64_t{2} << digits, hash.range) << hash.name;
  }
}

TEST(HashQuality, SquareMod61TakesThirtyOneValues) {
  const HashQuality one = hashQuality(Hash::mod61, {1, 0, 256});
  EXPECT_EQ(one.boxSide, 61);
  EXPECT_EQ(one.cells, 61u);
  EXPECT_EQ(one.distinct, 31u);  // research.md: 61 is prime, so (61 + 1) / 2 squares
  const HashQuality three = hashQuality(Hash::mod61, {3, 0, 256});
  EXPECT_EQ(three.distinct, 31u);  // the chain ends in h, whatever goes in
}

TEST(HashQuality, SquareMod61UsesTheCornerGradientsUnevenly) {
  const HashQuality q = hashQuality(Hash::mod61, {3, 0, 256});
  EXPECT_EQ(q.cornerUseRow, (std::vector<std::uint64_t>{9, 10, 8, 4, 4, 8, 10, 8}));
  std::uint64_t total = 0;
  for (std::uint64_t c : q.cornerUse) total += c;
  EXPECT_EQ(total, 61u * 61u * 61u);
}

TEST(HashQuality, PcgAvalanchesAndIsUnbiased) {
  const HashQuality q = hashQuality(Hash::pcg, {2, 0, 2048, 16});
  EXPECT_NEAR(q.avalanche, 0.5, 0.01);
  EXPECT_LT(q.maxDigitBias, 0.01);
  // 2^16 cells into 2^32 values: hardly any collisions.
  EXPECT_GT(q.distinct, q.cells - (std::uint64_t{1} << 16));
}

TEST(HashQuality, PermIgnoresCoordinateBitsAboveItsPeriod) {
  // Bits 8..15 of a coordinate do not reach perm's 256-entry table, so half
  // of the flipped input bits change nothing: avalanche about 0.25.
  const HashQuality q = hashQuality(Hash::perm, {2, 0, 2048});
  EXPECT_NEAR(q.avalanche, 0.25, 0.02);
  EXPECT_DOUBLE_EQ(q.maxAvalancheBias, 0.5);
  EXPECT_EQ(q.distinct, 256u);
}

TEST(HashQuality, SameOptionsSameNumbers) {
  const HashQuality a = hashQuality(Hash::mod289, {2, 7, 512});
  const HashQuality b = hashQuality(Hash::mod289, {2, 7, 512});
  EXPECT_EQ(a.avalanche, b.avalanche);
  EXPECT_EQ(a.digitOnes, b.digitOnes);
  EXPECT_EQ(a.cornerUse, b.cornerUse);
}

// The digits of the cells in render order, packed by hand.
std::vector<std::uint32_t> expectedWords(Hash hash, int dim, int words) {
  Variant v;
  v.dim = dim;
  v.hash = hash;
  const int digits = hashDigits(hash);
  std::vector<bool> bits;
  for (int n = 0; int(bits.size()) < 32 * words; ++n) {
    glm::ivec4 cell{0};
    cell[0] = n % kHashStreamSide;
    if (dim > 1) cell[1] = n / kHashStreamSide;
    const std::uint32_t d = leadingDigits(hash, ref::hash(v, cell), digits);
    for (int b = digits - 1; b >= 0; --b) bits.push_back((d >> b) & 1u);
  }
  std::vector<std::uint32_t> out(std::size_t(words), 0);
  for (std::size_t i = 0; i < out.size() * 32; ++i) out[i / 32] = (out[i / 32] << 1) | bits[i];
  return out;
}

TEST(HashStream, PacksLeadingDigitsInRenderOrder) {
  for (Hash hash : {Hash::mod61, Hash::pcg, Hash::perm}) {
    // 2D, far enough to wrap from x = 1023 to the next row.
    const int words = 1100 * hashDigits(hash) / 32 + 1;
    HashStream stream(hash, 2, 0);
    std::vector<std::uint32_t> got;
    for (int i = 0; i < words; ++i) got.push_back(stream.next());
    EXPECT_EQ(got, expectedWords(hash, 2, words)) << info(hash).name;
  }
}

TEST(HashStream, PcgWordsAreTheHashes) {
  HashStream stream(Hash::pcg, 3, 5);
  Variant v;
  v.hash = Hash::pcg;
  v.seed = 5;
  for (int x = 0; x < 8; ++x) EXPECT_EQ(stream.next(), ref::hash(v, glm::ivec4(x, 0, 0, 0)));
}

}  // namespace
}  // namespace noisegen::analyze
