// Olano's factorization on the CPU, by arithmetic (design.md section 4): the
// lookup-texture function of split `factorized` and the noise assembled from
// it as the shader assembles it from texture reads. Tests compare it with
// the direct reference (ref/reference.h) and the GPU bake with factorTexel().
#pragma once

#include <cstdint>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "ref/reference.h"
#include "variant/variant.h"

namespace noisegen::ref {

// The y offset of lattice layer (Z, W): h(Z + h(W + seed mod M)), W = 0 in 3D,
// so that H(X, Y, Z, W) == H2(X, Y + offset) with H2 the seed-0 2D hash.
std::uint32_t factorOffset(const Variant& variant, int z, int w);

// (zconst, zgrad, wgrad) at 2D lattice position cell + f: the corners'
// seed-0 2D hashes, gradients of variant.dim dimensions, blended in x and y
// with the fade weights (templates/split/factorized_bake.glsl).
glm::dvec3 factorTexel(const Variant& variant, const glm::ivec2& cell, const glm::dvec2& f);

// 3D: flerp(z, T(x, y + o(Z)).c + T.g z, T(x, y + o(Z + 1)).c + T.g (z - 1)); 4D
// from four layers. Equal to noise() up to the rounding of the reordered sums.
double factorizedNoise(const Variant& variant, const LatticePoint& point);

}  // namespace noisegen::ref
