// CPU reference of value noise (docs/variants.md "value"): each lattice point
// carries a value in (-1, 1) from the hash, and the fades interpolate the 2^n
// values around a point, first along x, then y, z, w. Double precision,
// written from the page independently of templates/value/.
#pragma once

#include <cstdint>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "ref/reference.h"
#include "ref/shaped.h"
#include "variant/variant.h"

namespace noisegen::ref {

// The value of hash value v: (2v + 1) / M - 1 for a hash with range M < 2^32,
// (2 (v >> 9) + 1) / 2^23 - 1 (its 23 leading bits) for a full-word hash.
double latticeValue(const Variant& variant, std::uint32_t v);

double valueNoise(const Variant& variant, const LatticePoint& point);

// With the --period (corners reduced mod P before hashing) and the analytic
// gradient.
ValueGradient valueLatticeNoise(const Variant& variant, const LatticePoint& point);

// Split factorized: (value noise of the seed-0 2D hash at cell + f, 0, 0).
// Value noise has no gradient term, so the layers' z (and w) gradients are 0
// and zconst is the 2D value noise itself.
glm::dvec3 valueFactorTexel(const Variant& variant, const glm::ivec2& cell, const glm::dvec2& f);

}  // namespace noisegen::ref
