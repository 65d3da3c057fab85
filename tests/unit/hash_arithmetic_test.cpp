// The arithmetic that makes the mod61 hash cheap on GPUs without changing a
// single output (templates/hash/mod61.glsl, templates/gradient/corner.glsl,
// docs/gpu-cost.md): each formula, written here as the template writes it in
// float arithmetic, against the integer one over every input the templates
// can give it, and the constant as glslang compiles it.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "compile/compile.h"
#include "gen/generate.h"

namespace noisegen {
namespace {

// 1/61 rounded up to the next float, as mod61.glsl writes it.
constexpr std::uint32_t kInv61Bits = 0x3C864B8Bu;
const float kInv61 = std::bit_cast<float>(kInv61Bits);

// Each operation rounded to float on its own, as SPIR-V's OpFMul and OpFSub
// are (volatile keeps the compiler from fusing or widening them).
float quotient(float t, float inverse) {
  volatile float product = t * inverse;
  return std::floor(product);
}

// ng_square_mod_exact(x) of mod61.glsl.
float squareModExact(float x) {
  volatile float t = x * x;
  volatile float q = quotient(t, kInv61);
  volatile float multiple = 61.0f * q;
  return t - multiple;
}

TEST(HashArithmetic, TheLiteralIsOneOver61RoundedUp) {
  // glslang reads the literal as a double and rounds it to float.
  EXPECT_EQ(std::bit_cast<std::uint32_t>(static_cast<float>(std::strtod("0.0163934436", nullptr))),
            kInv61Bits);
  const float nearest = 1.0f / 61.0f;
  EXPECT_EQ(std::nextafter(nearest, 1.0f), kInv61);
}

// ng_reduce_exact(x) of mod61.glsl.
float reduceExact(std::int32_t x) {
  volatile float high = float(x >> 16) * 22.0f;
  volatile float sum = high + float(x & 0xFFFF);
  volatile float y = sum + 720959.0f;
  volatile float q = quotient(y, kInv61);
  volatile float multiple = 61.0f * q;
  return y - multiple;
}

std::int32_t floorMod61(std::int64_t x) { return std::int32_t(((x % 61) + 61) % 61); }

TEST(HashArithmetic, FloatQuotientIsExactBelow2To21) {
  // Every whole t the chain divides: squares below 122^2, reductions' sums
  // from 63 to 1507368.
  for (std::uint32_t t = 0; t < (1u << 21); ++t)
    ASSERT_EQ(quotient(float(t), kInv61), float(t / 61u)) << t;
  // Rounded to nearest, 1/61 already fails at the first multiple.
  EXPECT_NE(quotient(61.0f, 1.0f / 61.0f), 1.0f);
}

TEST(HashArithmetic, ReductionEqualsTheIntegerRemainderAcrossThe32BitRange) {
  // The decomposition's sums stay within [63, 1507368] for every x: their
  // extremes are hi = -32768, lo = 0 and hi = 32767, lo = 65535.
  EXPECT_EQ(-32768 * 22 + 0 + 720959, 63);
  EXPECT_EQ(32767 * 22 + 65535 + 720959, 1507368);
  EXPECT_EQ(720959 % 61, 0);
  EXPECT_EQ(65536 % 61, 22);
  // Every x near zero and near both ends of the range, and a stride through
  // all of it (the quotient test covers every sum in between).
  const auto check = [](std::int64_t x) {
    ASSERT_EQ(reduceExact(std::int32_t(x)), float(floorMod61(x))) << x;
  };
  for (std::int64_t x = -(1 << 20); x <= (1 << 20); ++x) check(x);
  for (std::int64_t x = INT32_MIN; x < std::int64_t{INT32_MIN} + 70000; ++x) check(x);
  for (std::int64_t x = std::int64_t{INT32_MAX} - 70000; x <= INT32_MAX; ++x) check(x);
  for (std::int64_t x = INT32_MIN; x <= INT32_MAX; x += 4099) check(x);
}

TEST(HashArithmetic, SquareModEqualsTheIntegerFormulaForEverySumBelow122) {
  // A reduced coordinate (< 61) plus an inner hash (< 61).
  for (std::uint32_t x = 0; x < 122u; ++x)
    ASSERT_EQ(squareModExact(float(x)), float((x * x) % 61u)) << x;
}

TEST(HashArithmetic, HashTopEqualsTheDivisionForEveryHashAndDigitCount) {
  // ng_hash_top(v, k): floor(v * (NG_INV61 * 2^k)); the scaling is exact.
  for (std::uint32_t k = 0; k <= 8u; ++k) {
    const float scaled = kInv61 * float(1u << k);
    for (std::uint32_t v = 0; v < 61u; ++v)
      ASSERT_EQ(quotient(float(v), scaled), float((v << k) / 61u)) << v << " " << k;
  }
}

// ng_square_mod_top(x, k) of mod61.glsl: the digits as the low k bits of
// the quotient scaled by 2^k (the constant scaled, one product, truncated),
// without the remainder.
TEST(HashArithmetic, SquareModTopEqualsTheRemaindersDigitsForEverySumBelow122) {
  for (std::uint32_t x = 0; x < 122; ++x) {
    for (std::uint32_t k = 1; k <= 8; ++k) {
      volatile float square = float(x) * float(x);
      volatile float scaled = square * (kInv61 * float(1u << k));
      const auto whole = static_cast<std::uint32_t>(static_cast<std::int32_t>(scaled));
      const std::uint32_t digits = whole & ((1u << k) - 1u);
      ASSERT_EQ(digits, ((x * x) % 61u << k) / 61u) << "x " << x << ", k " << k;
      // The whole part above the digits is the quotient x^2 div 61.
      ASSERT_EQ(whole >> k, (x * x) / 61u) << "x " << x << ", k " << k;
    }
  }
}

TEST(HashArithmetic, SignOfBitTestsTheSameBitAsTheShift) {
  for (std::uint32_t t = 0; t < 16u; ++t) {
    for (std::uint32_t bit = 0; bit < 4u; ++bit)
      ASSERT_EQ((t & (1u << bit)) != 0u, ((t >> bit) & 1u) != 0u) << t << " " << bit;
  }
}

TEST(HashArithmetic, TheCompiledShaderCarriesTheRoundedUpConstant) {
  auto glsl = generateGlsl(Variant{}, ShaderForm::shader);
  ASSERT_TRUE(glsl.ok()) << glsl.error().message;
  auto spirv = compileCompute(glsl->source, glsl->name);
  ASSERT_TRUE(spirv.ok()) << spirv.error().message;
  EXPECT_NE(std::find(spirv->words.begin(), spirv->words.end(), kInv61Bits), spirv->words.end());
}

}  // namespace
}  // namespace noisegen
