// The CPU reference of each axis value, one function per registry row
// (variant/registry.h carries pointers to them): hashes, gradient sets and
// fades, in double precision or exact integers, written from
// docs/variants.md independently of the GLSL templates.
#pragma once

#include <cstdint>

#include <glm/vec4.hpp>

#include "variant/variant.h"

namespace noisegen::ref {

// Hashes: H(corner) in [0, M). Components of `corner` at index >= dim are
// treated as 0.
std::uint32_t permHash(const Variant& variant, const glm::ivec4& corner);
std::uint32_t pcgHash(const Variant& variant, const glm::ivec4& corner);
// XXH32 of the four coordinates (missing ones 0) as 16 little-endian bytes,
// seeded with the variant's seed.
std::uint32_t xxhash32Hash(const Variant& variant, const glm::ivec4& corner);
// pcg4d of the four coordinates (missing ones 0) after the seed's offset:
// all four words, and the first as the hash value.
glm::uvec4 pcg4dWords(const Variant& variant, const glm::ivec4& corner);
std::uint32_t pcg4dHash(const Variant& variant, const glm::ivec4& corner);
// The nested chain of every nested hash: always four levels, highest
// dimension innermost, each coordinate reduced mod M first, the row's
// nestStep as h (docs/variants.md "Hashes").
std::uint32_t nestedHash(const Variant& variant, const glm::ivec4& corner);

// Perlin's permutation as one step, perm[x & 255] (cellular noise chains it).
std::uint32_t permStep(std::uint32_t x);

// One level h(x) of the nested hashes, x in [0, 2M).
std::uint32_t squareMod61Step(std::uint32_t x);
std::uint32_t polynomialMod289Step(std::uint32_t x);

// One level of `hash`'s chain on coordinate q: h(mod(q, M) + inner), inner
// in [0, M). Nested hashes only.
std::uint32_t hashNest(Hash hash, int q, std::uint32_t inner);

// Gradient sets: the vector of hash value v.
glm::dvec4 sphereGradient(const Variant& variant, std::uint32_t v);
glm::dvec4 edgeGradient(const Variant& variant, std::uint32_t v);
glm::dvec4 cornerGradient(const Variant& variant, std::uint32_t v);

// top(v, k) = floor(v 2^k / M): the first k binary digits of v / M.
std::uint32_t leadingDigits(Hash hash, std::uint32_t v, int k);
// The k-bit table index of v: low bits for Perlin's hash, else leading digits.
std::uint32_t tableIndex(Hash hash, std::uint32_t v, int k);

// Fades and their derivatives.
double cubicFade(double t);
double quinticFade(double t);
double cubicFadeDerivative(double t);
double quinticFadeDerivative(double t);

}  // namespace noisegen::ref
