// CPU reference of simplex noise (docs/variants.md "simplex"): Perlin's
// skewed simplex grid, one radial kernel (r^2 - |d|^2)^4 dot(g, d) per
// corner of the simplex around a point, summed and scaled. Double precision
// (the skew of the integer cell in long double), written from the page
// independently of templates/simplex/.
#pragma once

#include <cstdint>

#include <glm/vec4.hpp>

#include "ref/reference.h"
#include "ref/shaped.h"
#include "variant/variant.h"

namespace noisegen::ref {

double simplexNoise(const Variant& variant, const LatticePoint& point);

// The value and its analytic gradient, sum of
// scale (t^4 g - 8 t^3 (g . d) d) over the corners with t = r^2 - |d|^2 > 0.
ValueGradient simplexLatticeNoise(const Variant& variant, const LatticePoint& point);

// Gustavson's gradients: the 12 cube edges by choose(v, 12) (2D: their x and
// y), the 32 vectors with one zero and three +-1 by choose(v, 32) in 4D.
glm::dvec4 simplexEdgeGradient(const Variant& variant, std::uint32_t v);

// webgl-noise's gradient of a mod289 value v, as its float32 arithmetic
// builds it (the grid points exactly as float rounds them), normalized by
// its Taylor inverse square root 1.79284291400159 - 0.85373472095314 |p|^2.
glm::dvec4 ashimaGradient(const Variant& variant, std::uint32_t v);

// A uniform choice in [0, n) from hash value v: v mod n for Perlin's
// permutation (Gustavson's perm[...] % 12), else floor(v n / M).
std::uint32_t hashChoice(Hash hash, std::uint32_t v, std::uint32_t n);

}  // namespace noisegen::ref
