// The CPU reference, written from docs/variants.md alone: the lattice noise
// of every variant, from the hash, gradient and fade functions its registry
// rows name (ref/lattice_functions.h). Only the fraction and the
// interpolation differ in precision from the GPU (double here, float there).
#include "ref/reference.h"

#include <array>
#include <cmath>
#include <cstddef>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "variant/registry.h"

namespace noisegen::ref {
namespace {

std::uint32_t asUnsigned(int value) { return static_cast<std::uint32_t>(value); }

// The 2^dim corner terms dot(g(H(P + c)), f - c); bit i of the index is c_i.
std::array<double, 16> cornerTerms(const Variant& variant, const LatticePoint& point) {
  std::array<double, 16> terms{};
  const int cornerCount = 1 << variant.dim;
  for (int index = 0; index < cornerCount; ++index) {
    glm::ivec4 corner{0};
    glm::dvec4 offset{0.0};
    for (int i = 0; i < variant.dim; ++i) {
      const int c = (index >> i) & 1;
      // Wrapping add: the GPU's int addition wraps, and C++ signed overflow
      // would be undefined.
      corner[i] = static_cast<int>(asUnsigned(point.cell[i]) + asUnsigned(c));
      offset[i] = point.frac[i] - c;
    }
    terms[static_cast<std::size_t>(index)] =
        glm::dot(gradient(variant, hash(variant, corner)), offset);
  }
  return terms;
}

double flerp(Fade fadeKind, double t, double a, double b) {
  return a + fade(fadeKind, t) * (b - a);
}

}  // namespace

LatticePoint splitPoint(const glm::dvec4& p) {
  LatticePoint point;
  for (int i = 0; i < 4; ++i) {
    const double cell = std::floor(p[i]);
    double frac = p[i] - cell;
    int cellIndex = static_cast<int>(cell);
    // A tiny negative p rounds p - floor(p) up to exactly 1; keep the
    // fraction in [0, 1) by moving to the next cell, where it is exactly 0.
    if (frac >= 1.0) {
      frac = 0.0;
      ++cellIndex;
    }
    point.cell[i] = cellIndex;
    point.frac[i] = frac;
  }
  return point;
}

std::uint32_t hash(const Variant& variant, const glm::ivec4& corner) {
  return info(variant.hash).reference(variant, corner);
}

glm::dvec4 gradient(const Variant& variant, std::uint32_t v) {
  return info(variant.gradient).reference(variant, v);
}

double fade(Fade fadeKind, double t) { return info(fadeKind).reference(t); }

double noise(const Variant& variant, const LatticePoint& point) {
  std::array<double, 16> terms = cornerTerms(variant, point);
  // Interpolate along x, then y, z, w: each pass halves the list, and after
  // it the lowest remaining index bit is the next axis.
  for (int axis = 0; axis < variant.dim; ++axis) {
    const int pairs = 1 << (variant.dim - axis - 1);
    for (int i = 0; i < pairs; ++i) {
      const auto low = static_cast<std::size_t>(2 * i);
      terms[static_cast<std::size_t>(i)] =
          flerp(variant.fade, point.frac[axis], terms[low], terms[low + 1]);
    }
  }
  return terms[0];
}

double noise(const Variant& variant, const glm::dvec4& p) { return noise(variant, splitPoint(p)); }

}  // namespace noisegen::ref
