// Olano's square-mod hash h(x) = x^2 mod 61, nested with the highest
// dimension innermost, always over four levels so that missing dimensions
// count as 0 and noise_n(p) == noise_{n+1}(p, 0) for every seed:
//   H = h(X + h(Y + h(Z + h(W + seed))))   (each coordinate reduced mod 61)
// Exact: every operand is a whole number below 2^21 (see the float chain).
// It defines what templates/hash/nested.glsl gives the other nested hashes
// (ng_reduce, ng_hash, ng_hash_nest, ng_hash_top, ng_hash_index), so its
// registry row names no skeleton: the chain runs in float, not in uint.
// Needs: NG_SEED (a uint literal).

const uint NG_HASH_RANGE = 61u;

// The chain runs in float: every operand is a whole number below 2^24, so
// additions, squares and the final subtraction are exact, and the quotient
// is exact with 1/61 rounded up to the next float (0x3C864B8B):
// floor(t * NG_INV61) == floor(t / 61) for every whole t below 2^21, where
// 1/61 rounded to nearest already fails at t = 61
// (tests/unit/hash_arithmetic_test.cpp checks every such t). On AMD GPUs this
// is four full-rate float instructions per level where `% 61` costs two
// quarter-rate integer multiplies and more (docs/gpu-cost.md).
const float NG_INV61 = 0.0163934436;

// x mod 61, non-negative, for every 32-bit x, as a whole float. With
// x = 65536 hi + lo (hi the upper half, signed; lo the lower, unsigned) and
// 65536 = 22 (mod 61), x = 22 hi + lo (mod 61); adding 61 * 11819 makes that
// a whole number from 63 to 1507368, exact in float, whose remainder is the
// float chain's (exact below 2^21). No integer division: a 32-bit division
// by 61 costs AMD GPUs two quarter-rate multiplies (docs/gpu-cost.md).
float ng_reduce_exact(int x) {
  float y = float(x >> 16) * 22.0 + float(x & 0xFFFF) + 720959.0;
  return y - 61.0 * floor(y * NG_INV61);
}

// Conversions between the chain's whole floats and uint go through int
// (the same values: all are below 2^31): lavapipe on AVX2 converts float to
// uint in six instructions and uint to float in five, against one each for
// int, and a corner gradient made three of them per corner
// (docs/performance.md, "Conversions through int").
uint ng_reduce(int x) { return uint(int(ng_reduce_exact(x))); }

// x^2 mod 61 for a whole x below 122 (a reduced coordinate plus an inner hash).
float ng_square_mod_exact(float x) {
  float t = x * x;
  return t - 61.0 * floor(t * NG_INV61);
}

// The first k binary digits of (x^2 mod 61) / 61 for a whole x below 122,
// ng_hash_top(ng_square_mod(x), k), without forming the remainder: the
// float quotient x^2 / 61 is exact in its whole part (above), so its
// fraction is the remainder over 61 off by under 3e-5, less than the 1/61
// (times 2^-k) that separates (x^2 mod 61) 2^k / 61 from the next whole
// number, and 0 or above when the remainder is 0. Scaled by 2^k first (the
// constant times 2^k: the same product times 2^k, exactly), the quotient's
// whole part is 2^k times x^2 div 61 plus those digits, so the digits are
// its low k bits: one product, one conversion (truncation is floor here,
// the product being positive) and a mask (tests/unit/hash_arithmetic_test.cpp
// checks every x and k <= 8). A caller that shifts one digit to the top
// bit (templates/shaping/runs.glsl) lets the compiler drop the mask.
uint ng_square_mod_top(float x, uint k) {
  return uint(int((x * x) * (NG_INV61 * float(1u << k)))) & ((1u << k) - 1u);
}

uint ng_square_mod(uint x) { return uint(int(ng_square_mod_exact(float(int(x))))); }

uint ng_hash(ivec4 q) {
  float v = float(NG_SEED % NG_HASH_RANGE);
  v = ng_square_mod_exact(ng_reduce_exact(q.w) + v);
  v = ng_square_mod_exact(ng_reduce_exact(q.z) + v);
  v = ng_square_mod_exact(ng_reduce_exact(q.y) + v);
  v = ng_square_mod_exact(ng_reduce_exact(q.x) + v);
  return uint(int(v));
}

// One level of the chain, h(mod(q) + inner) with inner in [0, M): the
// factorized split computes the y offset h(Z + h(W + seed)) with it.
uint ng_hash_nest(int q, uint inner) { return ng_square_mod(ng_reduce(q) + inner); }

// floor(v * 2^k / 61): the first k binary digits of v / 61, exact for every
// v < 61 and k <= 8 with the rounded-up 1/61 scaled by 2^k (exactly).
uint ng_hash_top(uint v, uint k) {
  return uint(int(floor(float(int(v)) * (NG_INV61 * float(1u << k)))));
}

// Leading digits, not low bits (design.md section 3).
uint ng_hash_index(uint v, uint k) { return ng_hash_top(v, k); }
