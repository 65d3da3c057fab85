#include "ref/value.h"

#include <array>
#include <cstddef>

#include "ref/cell_arithmetic.h"
#include "variant/registry.h"

namespace noisegen::ref {
namespace {

// The 2^dim corner values around `point` with their (zero) gradients, bit i
// of the index being c_i, the corners reduced mod the period when there is one.
std::array<ValueGradient, 16> cornerValues(const Variant& variant, const LatticePoint& point) {
  std::array<ValueGradient, 16> terms{};
  const bool periodic = hasPeriod(variant.shaping);
  for (int index = 0; index < (1 << variant.dim); ++index) {
    glm::ivec4 corner{0};
    for (int i = 0; i < variant.dim; ++i) {
      corner[i] = wrappingAdd(point.cell[i], (index >> i) & 1);
      if (periodic) corner[i] = nonNegativeMod(corner[i], variant.shaping.period[i]);
    }
    terms[static_cast<std::size_t>(index)].value = latticeValue(variant, hash(variant, corner));
  }
  return terms;
}

}  // namespace

double latticeValue(const Variant& variant, std::uint32_t v) {
  const std::uint64_t range = info(variant.hash).range;
  if (range == (std::uint64_t{1} << 32)) {
    return (2.0 * static_cast<double>(v >> 9) + 1.0) / 8388608.0 - 1.0;
  }
  return (2.0 * v + 1.0) / static_cast<double>(range) - 1.0;
}

ValueGradient valueLatticeNoise(const Variant& variant, const LatticePoint& point) {
  std::array<ValueGradient, 16> terms = cornerValues(variant, point);
  // Interpolate along x, then y, z, w; a blend a + u (b - a) along axis i
  // has gradient ga + u (gb - ga) + u' (b - a) e_i.
  for (int axis = 0; axis < variant.dim; ++axis) {
    const double t = point.frac[axis];
    const double u = fade(variant.fade, t);
    const double du = fadeDerivative(variant.fade, t);
    const int pairs = 1 << (variant.dim - axis - 1);
    for (int i = 0; i < pairs; ++i) {
      const ValueGradient& a = terms[static_cast<std::size_t>(2 * i)];
      const ValueGradient& b = terms[static_cast<std::size_t>(2 * i + 1)];
      ValueGradient out;
      out.value = a.value + u * (b.value - a.value);
      out.gradient = a.gradient + u * (b.gradient - a.gradient);
      out.gradient[axis] += du * (b.value - a.value);
      terms[static_cast<std::size_t>(i)] = out;
    }
  }
  return terms[0];
}

double valueNoise(const Variant& variant, const LatticePoint& point) {
  Variant plain = variant;
  plain.shaping.period = {0, 0, 0, 0};
  return valueLatticeNoise(plain, point).value;
}

glm::dvec3 valueFactorTexel(const Variant& variant, const glm::ivec2& cell, const glm::dvec2& f) {
  Variant plane = variant;
  plane.seed = 0;
  plane.dim = 2;
  plane.shaping = {};
  LatticePoint point;
  point.cell = {cell.x, cell.y, 0, 0};
  point.frac = {f.x, f.y, 0.0, 0.0};
  return {valueNoise(plane, point), 0.0, 0.0};
}

}  // namespace noisegen::ref
