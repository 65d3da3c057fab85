// Cellular noise on the CPU, from docs/variants.md "cellular" alone. Hashes
// are the registry rows' reference functions (exact 32-bit integers);
// positions and distances are double.
#include "ref/cellular.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "ref/cell_arithmetic.h"
#include "ref/lattice_functions.h"
#include "variant/registry.h"

namespace noisegen::ref {
namespace {

// The lower edge of a jittered box, a = (1 - jitter) / 2; its upper edge is 1 - a.
double boxLow(const Variant& variant) { return 0.5 * (1.0 - variant.cellular.jitter); }

// One more step of a small-range hash, for the point's further coordinates
// and its value.
std::uint32_t chainStep(const Variant& variant, std::uint32_t x) {
  const HashInfo& hash = info(variant.hash);
  return hash.nestStep != nullptr ? hash.nestStep(x) : permStep(x);
}

// webgl-noise's cellular: its hash permute(permute(permute(X) + Y) + Z) is
// the nested mod289 chain with x innermost, so the coordinates go in reversed.
CellFeature ashimaFeature(const Variant& variant, const glm::ivec4& cell) {
  glm::ivec4 reversed{0};
  for (int i = 0; i < variant.dim; ++i) reversed[i] = cell[variant.dim - 1 - i];
  const std::uint32_t p = hash(variant, reversed);
  // Offsets from the centre: base-7 digits on a 7-step grid (x, y) and
  // floor(p / 49) on a 6-step one (z), as its K, Ko, Kz, Kzo constants place them.
  const glm::dvec4 o{(p % 7u) / 7.0 - 3.0 / 7.0, ((p / 7u) % 7u) / 7.0 - 3.0 / 7.0,
                     (p / 49u) / 6.0 - 5.0 / 12.0, 0.0};
  CellFeature out;
  for (int i = 0; i < variant.dim; ++i) out.point[i] = 0.5 - variant.cellular.jitter * o[i];
  out.value = (2.0 * p + 1.0) / 289.0 - 1.0;
  return out;
}

}  // namespace

CellFeature cellularFeature(const Variant& variant, const glm::ivec4& cell) {
  if (variant.gradient == Gradient::ashima) return ashimaFeature(variant, cell);
  const HashInfo& row = info(variant.hash);
  glm::dvec4 unit{0.0};
  CellFeature out;
  if (row.wordCount >= 4) {
    // The 24 leading bits of word i, at the centre of their step; the value
    // from the four words' xor, as value noise reads a full word.
    const glm::uvec4 w = row.words(variant, cell);
    for (int i = 0; i < variant.dim; ++i) unit[i] = ((w[i] >> 8) + 0.5) / 16777216.0;
    const std::uint32_t v = w.x ^ w.y ^ w.z ^ w.w;
    out.value = (2.0 * static_cast<double>(v >> 9) + 1.0) / 8388608.0 - 1.0;
  } else {
    // c_0 = H(cell), c_i = h(c_0 + i): the chain's step gives the further
    // coordinates and, with i = dim, the value.
    const auto m = static_cast<double>(row.range);
    const std::uint32_t v = hash(variant, cell);
    for (int i = 0; i < variant.dim; ++i) {
      const std::uint32_t c = i == 0 ? v : chainStep(variant, v + static_cast<std::uint32_t>(i));
      unit[i] = (c + 0.5) / m;
    }
    const std::uint32_t c = chainStep(variant, v + static_cast<std::uint32_t>(variant.dim));
    out.value = (2.0 * c + 1.0) / m - 1.0;
  }
  for (int i = 0; i < variant.dim; ++i) {
    out.point[i] = 0.5 + variant.cellular.jitter * (unit[i] - 0.5);
  }
  return out;
}

double cellularDistance(const Variant& variant, const glm::dvec4& d) {
  double sum = 0.0;
  for (int i = 0; i < variant.dim; ++i) {
    switch (variant.cellular.metric) {
      case Metric::euclidean:
      case Metric::squared:
        sum += d[i] * d[i];
        break;
      case Metric::manhattan:
        sum += std::abs(d[i]);
        break;
      case Metric::chebyshev:
        sum = std::max(sum, std::abs(d[i]));
        break;
    }
  }
  return variant.cellular.metric == Metric::euclidean ? std::sqrt(sum) : sum;
}

double ringBound(const Variant& variant, const LatticePoint& point, int r) {
  double margin = 0.5;
  for (int i = 0; i < variant.dim; ++i) {
    margin = std::min({margin, point.frac[i], 1.0 - point.frac[i]});
  }
  return r + boxLow(variant) + margin;
}

double cellularBound(const Variant& variant) {
  if (variant.cellular.feature == Feature::cell) return 1.0;
  // F2 <= the farther of the own cell's point and the next cell's along x:
  // per axis at most b = 1 - a, and 1 + b along x.
  const double b = 1.0 - boxLow(variant);
  const int rest = variant.dim - 1;
  switch (variant.cellular.metric) {
    case Metric::euclidean:
      return std::sqrt((1.0 + b) * (1.0 + b) + rest * b * b);
    case Metric::squared:
      return (1.0 + b) * (1.0 + b) + rest * b * b;
    case Metric::manhattan:
      return 1.0 + b + rest * b;
    case Metric::chebyshev:
      break;
  }
  return 1.0 + b;
}

int cellularRingCap(const Variant& variant) {
  // webgl-noise's cellular searches its 3x3 (3x3x3) window, and the preset
  // reproduces it, misses included (docs/variants.md gives the measured error).
  if (variant.gradient == Gradient::ashima) return 1;
  Variant distance = variant;
  distance.cellular.feature = Feature::f2;
  if (distance.cellular.metric == Metric::squared) distance.cellular.metric = Metric::euclidean;
  const double bound = cellularBound(distance);
  return std::max(1, static_cast<int>(std::ceil(bound - boxLow(variant))));
}

CellularSearch cellularSearch(const Variant& variant, const LatticePoint& point, int ringLimit) {
  const int dim = variant.dim;
  const bool periodic = hasPeriod(variant.shaping);
  const bool second = info(variant.cellular.feature).readsSecond;
  const int cap = ringLimit >= 0 ? ringLimit : cellularRingCap(variant);
  CellularSearch out;
  out.f1 = out.f2 = std::numeric_limits<double>::infinity();
  for (int r = 0; r <= cap; ++r) {
    const int side = 2 * r + 1;
    int count = 1;
    for (int i = 0; i < dim; ++i) count *= side;
    for (int index = 0; index < count; ++index) {
      glm::ivec4 offset{0};
      int rest = index, reach = 0;
      for (int i = 0; i < dim; ++i) {
        offset[i] = rest % side - r;
        rest /= side;
        reach = std::max(reach, std::abs(offset[i]));
      }
      if (reach != r) continue;  // an inner ring, visited already
      glm::ivec4 cell{0};
      for (int i = 0; i < dim; ++i) {
        cell[i] = wrappingAdd(point.cell[i], offset[i]);
        if (periodic) cell[i] = nonNegativeMod(cell[i], variant.shaping.period[i]);
      }
      const CellFeature feature = cellularFeature(variant, cell);
      glm::dvec4 d{0.0};
      for (int i = 0; i < dim; ++i) d[i] = point.frac[i] - (offset[i] + feature.point[i]);
      const double distance = cellularDistance(variant, d);
      if (distance < out.f1) {
        out.f2 = out.f1;
        out.second = out.nearest;
        out.f1 = distance;
        out.nearest = d;
        out.value = feature.value;
      } else if (distance < out.f2) {
        out.f2 = distance;
        out.second = d;
      }
    }
    out.rings = r;
    double bound = ringBound(variant, point, r);
    if (variant.cellular.metric == Metric::squared) bound *= bound;
    if ((second ? out.f2 : out.f1) <= bound) break;
  }
  return out;
}

namespace {

// The gradient of the metric's distance at displacement d (point minus
// feature point).
glm::dvec4 distanceGradient(const Variant& variant, const glm::dvec4& d) {
  glm::dvec4 g{0.0};
  const int dim = variant.dim;
  switch (variant.cellular.metric) {
    case Metric::euclidean: {
      const double length = cellularDistance(variant, d);
      if (length > 0.0) {
        for (int i = 0; i < dim; ++i) g[i] = d[i] / length;
      }
      break;
    }
    case Metric::squared:
      for (int i = 0; i < dim; ++i) g[i] = 2.0 * d[i];
      break;
    case Metric::manhattan:
      for (int i = 0; i < dim; ++i) g[i] = d[i] > 0.0 ? 1.0 : (d[i] < 0.0 ? -1.0 : 0.0);
      break;
    case Metric::chebyshev: {
      int axis = 0;
      for (int i = 1; i < dim; ++i) {
        if (std::abs(d[i]) > std::abs(d[axis])) axis = i;
      }
      g[axis] = d[axis] > 0.0 ? 1.0 : (d[axis] < 0.0 ? -1.0 : 0.0);
      break;
    }
  }
  return g;
}

}  // namespace

ValueGradient cellularLatticeNoise(const Variant& variant, const LatticePoint& point) {
  const CellularSearch s = cellularSearch(variant, point);
  ValueGradient out;
  switch (variant.cellular.feature) {
    case Feature::f1:
      out.value = s.f1;
      out.gradient = distanceGradient(variant, s.nearest);
      break;
    case Feature::f2:
      out.value = s.f2;
      out.gradient = distanceGradient(variant, s.second);
      break;
    case Feature::f2f1:
      out.value = s.f2 - s.f1;
      out.gradient = distanceGradient(variant, s.second) - distanceGradient(variant, s.nearest);
      break;
    case Feature::cell:
      out.value = s.value;
      break;
  }
  return out;
}

double cellularNoise(const Variant& variant, const LatticePoint& point) {
  Variant plain = variant;
  plain.shaping.period = {0, 0, 0, 0};
  return cellularLatticeNoise(plain, point).value;
}

}  // namespace noisegen::ref
