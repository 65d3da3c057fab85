// The shaped variants on the CPU, from docs/shaping.md alone. Integer steps
// (cells, periods) are exact 32-bit arithmetic as on the GPU; fractions and
// sums are double.
#include "ref/shaped.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>

#include <glm/geometric.hpp>

#include "ref/cell_arithmetic.h"
#include "variant/registry.h"

namespace noisegen::ref {
namespace {

// Corner coordinate as hashed: reduced mod the period when there is one.
glm::ivec4 periodic(const Variant& variant, glm::ivec4 q) {
  if (!hasPeriod(variant.shaping)) return q;
  for (int axis = 0; axis < variant.dim; ++axis)
    q[axis] = nonNegativeMod(q[axis], variant.shaping.period[axis]);
  return q;
}

// What a fractal's cells are kept modulo on axis `axis`: the period, else the
// hash's own period, else 0 (32-bit wrap-around, pcg).
int cellModulus(const Variant& variant, int axis) {
  if (hasPeriod(variant.shaping)) return variant.shaping.period[axis];
  return latticePeriod(variant);
}

// One interpolation step along `axis` of (value, gradient) pairs.
ValueGradient blend(const ValueGradient& a, const ValueGradient& b, double u, double du, int axis) {
  ValueGradient out;
  out.value = a.value + u * (b.value - a.value);
  out.gradient = a.gradient + u * (b.gradient - a.gradient);
  out.gradient[axis] += du * (b.value - a.value);
  return out;
}

double sumOfGains(const Shaping& s) {
  double sum = 0.0, amplitude = 1.0;
  for (int k = 0; k < s.octaves; ++k) {
    sum += amplitude;
    amplitude *= s.gain;
  }
  return sum;
}

}  // namespace

double fadeDerivative(Fade fadeKind, double t) { return info(fadeKind).derivative(t); }

ValueGradient latticeNoise(const Variant& variant, const LatticePoint& point) {
  return info(variant.family).valueGradient(variant, point);
}

ValueGradient gradientLatticeNoise(const Variant& variant, const LatticePoint& point) {
  std::array<ValueGradient, 16> terms{};
  const int corners = 1 << variant.dim;
  for (int index = 0; index < corners; ++index) {
    glm::ivec4 corner{0};
    glm::dvec4 offset{0.0};
    for (int i = 0; i < variant.dim; ++i) {
      const int c = (index >> i) & 1;
      corner[i] = wrappingAdd(point.cell[i], c);
      offset[i] = point.frac[i] - c;
    }
    const glm::dvec4 g = gradient(variant, hash(variant, periodic(variant, corner)));
    // term = dot(g, f - c): its gradient is g itself.
    terms[static_cast<std::size_t>(index)] = {glm::dot(g, offset), g};
  }
  for (int axis = 0; axis < variant.dim; ++axis) {
    const double t = point.frac[axis];
    const double u = fade(variant.fade, t);
    const double du = fadeDerivative(variant.fade, t);
    const int pairs = 1 << (variant.dim - axis - 1);
    for (int i = 0; i < pairs; ++i) {
      const auto low = static_cast<std::size_t>(2 * i);
      terms[static_cast<std::size_t>(i)] = blend(terms[low], terms[low + 1], u, du, axis);
    }
  }
  return terms[0];
}

LatticePoint octavePoint(const Variant& variant, const LatticePoint& point, int octave) {
  const Shaping& s = variant.shaping;
  const int lacunarity = integerLacunarity(s);
  LatticePoint out;
  if (octave == 0 || lacunarity != 0) {
    // Exact: L * (C + F) = L * C + floor(L * F) + fract(L * F), the cell kept
    // modulo the period (or the hash's) so that it never overflows.
    glm::ivec4 cell = point.cell;
    glm::dvec4 frac = point.frac;
    for (int axis = 0; axis < variant.dim; ++axis) {
      const int modulus = cellModulus(variant, axis);
      if (modulus > 0) cell[axis] = nonNegativeMod(cell[axis], modulus);
    }
    for (int k = 1; k <= octave; ++k) {
      for (int axis = 0; axis < variant.dim; ++axis) {
        const double t = frac[axis] * lacunarity;
        const double whole = std::floor(t);
        frac[axis] = t - whole;
        const int modulus = cellModulus(variant, axis);
        if (modulus > 0) {
          cell[axis] = (cell[axis] * lacunarity + static_cast<int>(whole)) % modulus;
        } else {
          cell[axis] = static_cast<int>(asUnsigned(cell[axis]) * asUnsigned(lacunarity) +
                                        asUnsigned(static_cast<int>(whole)));
        }
      }
    }
    out.cell = cell;
    out.frac = frac;
  } else {
    // Non-integer lacunarity: the position itself, scaled (float precision
    // far from the origin, as docs/shaping.md says).
    double scale = 1.0;
    for (int k = 1; k <= octave; ++k) scale *= s.lacunarity;
    for (int axis = 0; axis < variant.dim; ++axis) {
      const double x = (static_cast<double>(point.cell[axis]) + point.frac[axis]) * scale;
      const double whole = std::floor(x);
      // Cells beyond 32 bits wrap, as integers do (no undefined conversion).
      double wrapped = whole - 4294967296.0 * std::floor(whole / 4294967296.0);
      if (!(wrapped >= 0.0 && wrapped < 4294967296.0)) wrapped = 0.0;
      out.cell[axis] = static_cast<int>(static_cast<std::uint32_t>(wrapped));
      out.frac[axis] = x - whole;
    }
  }
  if (octave > 0) {
    // k * shift = whole + part: the whole cells go to the cell, only the
    // part (< 1) to the fraction, so the fraction keeps its precision.
    for (int axis = 0; axis < variant.dim; ++axis) {
      const double shift = octave * kOctaveShift[static_cast<std::size_t>(axis)];
      const double shiftWhole = std::floor(shift);
      const double x = out.frac[axis] + (shift - shiftWhole);
      const double whole = std::floor(x);
      out.frac[axis] = x - whole;
      out.cell[axis] =
          wrappingAdd(out.cell[axis], static_cast<int>(whole) + static_cast<int>(shiftWhole));
    }
  }
  return out;
}

ValueGradient fractal(const Variant& variant, const LatticePoint& point) {
  const Shaping& s = variant.shaping;
  if (s.fractal == Fractal::none) return latticeNoise(variant, point);
  ValueGradient sum;
  double amplitude = 1.0, frequency = 1.0;
  for (int k = 0; k < s.octaves; ++k) {
    const ValueGradient n = latticeNoise(variant, octavePoint(variant, point, k));
    const double sign = n.value < 0.0 ? -1.0 : 1.0;
    double value = n.value;
    glm::dvec4 slope = n.gradient;
    if (s.fractal == Fractal::turbulence) {
      value = std::abs(n.value);
      slope *= sign;
    } else if (s.fractal == Fractal::ridged) {
      const double ridge = 1.0 - std::min(std::abs(n.value), 1.0);
      value = ridge * ridge;
      slope *= std::abs(n.value) < 1.0 ? -2.0 * ridge * sign : 0.0;
    }
    sum.value += amplitude * value;
    sum.gradient += (amplitude * frequency) * slope;
    amplitude *= s.gain;
    frequency *= s.lacunarity;
  }
  const double norm = sumOfGains(s);
  sum.value /= norm;
  sum.gradient /= norm;
  return sum;
}

glm::dvec3 pattern(const Variant& variant, const LatticePoint& point) {
  const Shaping& s = variant.shaping;
  const double v = fractal(variant, point).value;
  glm::dvec4 p{0.0};
  for (int axis = 0; axis < variant.dim; ++axis) p[axis] = point.cell[axis] + point.frac[axis];
  if (s.pattern == Pattern::wood) {
    // Rings around the pattern axis, moved by the noise: r is the distance
    // from that axis (the two other coordinates).
    const int a = s.patternAxis == 0 ? 1 : 0;
    const int b = s.patternAxis == 2 ? 1 : 2;
    const double radius = std::sqrt(p[a] * p[a] + p[b] * p[b]);
    const double ring = s.frequency * radius + s.strength * v;
    const double t = ring - std::floor(ring);
    const double w = t * t;
    const glm::dvec3 light{0.86, 0.64, 0.40}, dark{0.52, 0.30, 0.12};
    return light + w * (dark - light);
  }
  // Marble: veins of sin(x + turbulence).
  const double phase = 2.0 * std::numbers::pi * (s.frequency * p.x + s.strength * v);
  const double w = std::sqrt(0.5 + 0.5 * std::sin(phase));
  const glm::dvec3 vein{0.22, 0.22, 0.30}, stone{0.93, 0.92, 0.88};
  return vein + w * (stone - vein);
}

Sample sample(const Variant& variant, const LatticePoint& point) {
  Sample out;
  if (variant.shaping.pattern != Pattern::none) {
    const glm::dvec3 rgb = pattern(variant, point);
    out.channels = {rgb.x, rgb.y, rgb.z, 0.0, 0.0};
    out.count = 3;
    return out;
  }
  if (!isShaped(variant.shaping)) {
    out.channels[0] = noise(variant, point);
    return out;
  }
  const ValueGradient vg = fractal(variant, point);
  out.channels[0] = vg.value;
  if (variant.shaping.derivatives) {
    for (int axis = 0; axis < variant.dim; ++axis)
      out.channels[static_cast<std::size_t>(axis + 1)] = vg.gradient[axis];
    out.count = 1 + variant.dim;
  }
  return out;
}

}  // namespace noisegen::ref
