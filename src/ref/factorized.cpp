#include "ref/factorized.h"

#include <array>

#include "ref/lattice_functions.h"
#include "variant/registry.h"

namespace noisegen::ref {
namespace {

double lerp(double t, double a, double b) { return a + t * (b - a); }

}  // namespace

std::uint32_t factorOffset(const Variant& variant, int z, int w) {
  const auto seed = static_cast<std::uint32_t>(variant.seed % info(variant.hash).range);
  return hashNest(variant.hash, z, hashNest(variant.hash, w, seed));
}

glm::dvec3 factorTexel(const Variant& variant, const glm::ivec2& cell, const glm::dvec2& f) {
  Variant seed0 = variant;
  seed0.seed = 0;
  std::array<glm::dvec3, 4> corners{};
  for (int c = 0; c < 4; ++c) {
    const int cx = c & 1;
    const int cy = c >> 1;
    const glm::dvec4 g = gradient(variant, hash(seed0, glm::ivec4(cell.x + cx, cell.y + cy, 0, 0)));
    corners[std::size_t(c)] = {g.x * (f.x - cx) + g.y * (f.y - cy), g.z, g.w};
  }
  const double u = fade(variant.fade, f.x);
  const double v = fade(variant.fade, f.y);
  glm::dvec3 out;
  for (int i = 0; i < 3; ++i) {
    out[i] = lerp(v, lerp(u, corners[0][i], corners[1][i]), lerp(u, corners[2][i], corners[3][i]));
  }
  return out;
}

double factorizedNoise(const Variant& variant, const LatticePoint& point) {
  const glm::ivec4& cell = point.cell;
  const glm::dvec4& f = point.frac;
  const auto texel = [&](int dz, int dw) {
    const int w = variant.dim == 4 ? cell.w + dw : 0;
    const auto offset = static_cast<int>(factorOffset(variant, cell.z + dz, w));
    return factorTexel(variant, {cell.x, cell.y + offset}, {f.x, f.y});
  };
  const double fz = fade(variant.fade, f.z);
  if (variant.dim == 3) {
    const glm::dvec3 a = texel(0, 0);
    const glm::dvec3 b = texel(1, 0);
    return lerp(fz, a.x + a.y * f.z, b.x + b.y * (f.z - 1.0));
  }
  const glm::dvec3 t00 = texel(0, 0);
  const glm::dvec3 t10 = texel(1, 0);
  const glm::dvec3 t01 = texel(0, 1);
  const glm::dvec3 t11 = texel(1, 1);
  const double n00 = t00.x + t00.y * f.z + t00.z * f.w;
  const double n10 = t10.x + t10.y * (f.z - 1.0) + t10.z * f.w;
  const double n01 = t01.x + t01.y * f.z + t01.z * (f.w - 1.0);
  const double n11 = t11.x + t11.y * (f.z - 1.0) + t11.z * (f.w - 1.0);
  return lerp(fade(variant.fade, f.w), lerp(fz, n00, n10), lerp(fz, n01, n11));
}

}  // namespace noisegen::ref
