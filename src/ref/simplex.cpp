#include "ref/simplex.h"

#include <array>
#include <cmath>
#include <cstddef>

#include <glm/geometric.hpp>

#include "variant/registry.h"

namespace noisegen::ref {
namespace {

std::uint32_t asUnsigned(int value) { return static_cast<std::uint32_t>(value); }

// Skew F = (sqrt(n + 1) - 1) / n and unskew G = (1 - 1 / sqrt(n + 1)) / n;
// 1D uses the integer lattice itself (F = G = 0).
long double skewFactor(int n) {
  if (n == 1) return 0.0L;
  return (std::sqrt(static_cast<long double>(n + 1)) - 1.0L) / n;
}
double unskewFactor(int n) {
  if (n == 1) return 0.0;
  return (1.0 - 1.0 / std::sqrt(static_cast<double>(n + 1))) / n;
}

// One corner of the simplex around a point: its skewed lattice coordinates
// and the offset from it to the point.
struct Corner {
  glm::ivec4 lattice{0};
  glm::dvec4 offset{0.0};
};

// The n + 1 corners of the simplex that holds cell + frac.
std::array<Corner, 5> simplexCorners(int n, const LatticePoint& point) {
  const long double F = skewFactor(n);
  const double G = unskewFactor(n);
  // The skew F (x + y + ...) of the integer cell, split into whole and
  // fraction in long double, so the simplex is found exactly far from the
  // origin; the rest is small numbers.
  std::uint32_t cellSum = 0;
  double fracSum = 0.0;
  for (int i = 0; i < n; ++i) {
    cellSum += asUnsigned(point.cell[i]);
    fracSum += point.frac[i];
  }
  const long double skewed = F * static_cast<long double>(static_cast<int>(cellSum));
  const long double whole = std::floor(skewed);
  const double a = static_cast<double>(skewed - whole);
  const auto wholeWrapped = static_cast<std::int64_t>(whole);
  const double t = a + static_cast<double>(F) * fracSum;
  glm::ivec4 k{0};
  int kSum = 0;
  for (int i = 0; i < n; ++i) {
    k[i] = static_cast<int>(std::floor(point.frac[i] + t));
    kSum += k[i];
  }
  // d0 = p - unskew(K): f - k + G sum(k) + a (1 - n G), since the cell's part
  // G S - A (1 - n G) equals a / (1 + n F) = a (1 - n G).
  glm::dvec4 d0{0.0};
  for (int i = 0; i < n; ++i) d0[i] = point.frac[i] - k[i] + G * kSum + a * (1.0 - n * G);
  // Rank of each axis by its offset, ties to the lower axis.
  std::array<int, 4> rank{0, 0, 0, 0};
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      if (d0[i] >= d0[j]) {
        ++rank[static_cast<std::size_t>(i)];
      } else {
        ++rank[static_cast<std::size_t>(j)];
      }
    }
  }
  std::array<Corner, 5> corners{};
  for (int m = 0; m <= n; ++m) {
    Corner& c = corners[static_cast<std::size_t>(m)];
    for (int i = 0; i < n; ++i) {
      const int e = rank[static_cast<std::size_t>(i)] >= n - m ? 1 : 0;
      const auto base = static_cast<std::int64_t>(point.cell[i]) + wholeWrapped + k[i] + e;
      c.lattice[i] = static_cast<int>(static_cast<std::uint32_t>(base));
      c.offset[i] = d0[i] - e + m * G;
    }
  }
  return corners;
}

// The hash of a simplex corner: chains run with the highest dimension
// innermost (Gustavson's perm[i + perm[j + perm[k]]]), so a hash whose own
// chain runs x innermost reads the coordinates reversed.
std::uint32_t cornerHash(const Variant& variant, const glm::ivec4& lattice) {
  if (!info(variant.hash).xInnermost) return hash(variant, lattice);
  glm::ivec4 reversed{0};
  for (int i = 0; i < variant.dim; ++i) reversed[i] = lattice[variant.dim - 1 - i];
  return hash(variant, reversed);
}

// Gustavson's grad3, the 12 cube-edge midpoints in his order.
constexpr std::array<glm::dvec4, 12> kGrad3{
    glm::dvec4{1, 1, 0, 0},   glm::dvec4{-1, 1, 0, 0},  glm::dvec4{1, -1, 0, 0},
    glm::dvec4{-1, -1, 0, 0}, glm::dvec4{1, 0, 1, 0},   glm::dvec4{-1, 0, 1, 0},
    glm::dvec4{1, 0, -1, 0},  glm::dvec4{-1, 0, -1, 0}, glm::dvec4{0, 1, 1, 0},
    glm::dvec4{0, -1, 1, 0},  glm::dvec4{0, 1, -1, 0},  glm::dvec4{0, -1, -1, 0}};

// Gustavson's grad4 entry k: axis k / 8 is 0; the other three axes, in
// increasing order, are -1 where bits 2, 1, 0 of k are set.
glm::dvec4 grad4(std::uint32_t k) {
  glm::dvec4 g{0.0};
  int bit = 2;
  for (int axis = 0; axis < 4; ++axis) {
    if (axis == static_cast<int>(k >> 3)) continue;
    g[axis] = ((k >> bit) & 1u) ? -1.0 : 1.0;
    --bit;
  }
  return g;
}

float fract(float x) { return x - std::floor(x); }

// The Taylor approximation of 1 / sqrt(r) that webgl-noise normalizes with.
double taylorInverseSqrt(double r) { return 1.79284291400159 - 0.85373472095314 * r; }

}  // namespace

std::uint32_t hashChoice(Hash hashKind, std::uint32_t v, std::uint32_t n) {
  const HashInfo& row = info(hashKind);
  if (row.lowBitIndex) return v % n;
  return static_cast<std::uint32_t>(std::uint64_t{v} * n / row.range);
}

glm::dvec4 simplexEdgeGradient(const Variant& variant, std::uint32_t v) {
  if (variant.dim == 4) return grad4(hashChoice(variant.hash, v, 32));
  glm::dvec4 g = kGrad3[hashChoice(variant.hash, v, 12)];
  for (int i = variant.dim; i < 4; ++i) g[i] = 0.0;
  return g;
}

glm::dvec4 ashimaGradient(const Variant& variant, std::uint32_t v) {
  // Every step in float, in webgl-noise's order: its grid points are what
  // float32 rounds them to (4D's mod 7 digits, for one, differ from exact
  // arithmetic at 160 of the 289 values).
  const float p = static_cast<float>(v);
  glm::dvec4 g{0.0};
  if (variant.dim == 2) {
    // 41 points on a line, folded onto a diamond.
    const float x = 2.0f * fract(p * 0.024390243902439f) - 1.0f;
    const float h = std::fabs(x) - 0.5f;
    const float a0 = x - std::floor(x + 0.5f);
    g = {a0, h, 0.0, 0.0};
  } else if (variant.dim == 3) {
    // 7x7 points over a square, folded onto an octahedron.
    const float n = 0.142857142857f;
    const float step = n * 2.0f;
    const float offset = n * 0.5f - 1.0f;
    const float j = p - 49.0f * std::floor(p * n * n);
    const float xi = std::floor(j * n);
    const float yi = std::floor(j - 7.0f * xi);
    const float x = xi * step + offset;
    const float y = yi * step + offset;
    const float h = 1.0f - std::fabs(x) - std::fabs(y);
    const float fold = h <= 0.0f ? -1.0f : 0.0f;
    const float sx = std::floor(x) * 2.0f + 1.0f;
    const float sy = std::floor(y) * 2.0f + 1.0f;
    g = {x + sx * fold, y + sy * fold, h, 0.0};
  } else {
    // 7x7x6 points over a cube, folded onto a cross polytope.
    const float ip[3] = {1.0f / 294.0f, 1.0f / 49.0f, 1.0f / 7.0f};
    float c[4];
    float absSum = 0.0f;
    for (int i = 0; i < 3; ++i) {
      c[i] = std::floor(fract(p * ip[i]) * 7.0f) * ip[2] - 1.0f;
      absSum += std::fabs(c[i]);
    }
    c[3] = 1.5f - absSum;
    if (c[3] < 0.0f) {
      for (int i = 0; i < 3; ++i) c[i] += c[i] < 0.0f ? 1.0f : -1.0f;
    }
    g = {c[0], c[1], c[2], c[3]};
  }
  return g * taylorInverseSqrt(glm::dot(g, g));
}

ValueGradient simplexLatticeNoise(const Variant& variant, const LatticePoint& point) {
  const int n = variant.dim;
  const FamilyGradient& kernel = *familyGradient(variant);
  const double r2 = kernel.radiusSquared[static_cast<std::size_t>(n - 1)];
  const double scale = kernel.scale[static_cast<std::size_t>(n - 1)];
  ValueGradient out;
  const std::array<Corner, 5> corners = simplexCorners(n, point);
  for (int m = 0; m <= n; ++m) {
    const Corner& c = corners[static_cast<std::size_t>(m)];
    const double t = r2 - glm::dot(c.offset, c.offset);
    if (t <= 0.0) continue;
    const glm::dvec4 g = gradient(variant, cornerHash(variant, c.lattice));
    const double gd = glm::dot(g, c.offset);
    const double t2 = t * t;
    out.value += t2 * t2 * gd;
    out.gradient += t2 * t2 * g - 8.0 * t2 * t * gd * c.offset;
  }
  out.value *= scale;
  out.gradient *= scale;
  return out;
}

double simplexNoise(const Variant& variant, const LatticePoint& point) {
  return simplexLatticeNoise(variant, point).value;
}

}  // namespace noisegen::ref
