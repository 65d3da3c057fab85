// CPU reference of every variant, in double precision with GLM, written from
// docs/variants.md independently of the GLSL templates. Tests compare the GPU
// against it; `noisegen eval --backend cpu` serves it.
#pragma once

#include <cstdint>

#include <glm/vec4.hpp>

#include "variant/variant.h"

namespace noisegen::ref {

// A point split into its integer lattice cell and its fraction in [0, 1).
// Components at index >= dim are ignored (treated as 0).
struct LatticePoint {
  glm::ivec4 cell{0};
  glm::dvec4 frac{0.0};
};

// floor() split of a double-precision point.
LatticePoint splitPoint(const glm::dvec4& p);

// The lattice hash H of a corner, in [0, M) (docs/variants.md "Hashes").
std::uint32_t hash(const Variant& variant, const glm::ivec4& corner);

// The gradient vector for hash value v; components >= dim are 0.
glm::dvec4 gradient(const Variant& variant, std::uint32_t v);

double fade(Fade fade, double t);

// The noise value, by the variant's family (its row's reference). Only
// variant.dim components of the point are read.
double noise(const Variant& variant, const LatticePoint& point);
// The gradient family's lattice noise (docs/variants.md "Notation").
double gradientNoise(const Variant& variant, const LatticePoint& point);
double noise(const Variant& variant, const glm::dvec4& p);

}  // namespace noisegen::ref
