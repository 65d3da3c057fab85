// CPU reference of the shaped variants (docs/shaping.md): lattice noise with a
// tiling period and its analytic gradient, fractal sums, wood and marble,
// written from the page independently of templates/shaping/. Double precision.
#pragma once

#include <array>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "ref/reference.h"
#include "variant/variant.h"

namespace noisegen::ref {

// A value and its gradient with respect to the point (lattice units);
// components >= dim are 0.
struct ValueGradient {
  double value = 0.0;
  glm::dvec4 gradient{0.0};
};

// The lattice noise of docs/variants.md, with every corner coordinate reduced
// mod the --period (when the variant has one) before hashing, and its
// analytic gradient.
ValueGradient latticeNoise(const Variant& variant, const LatticePoint& point);

// The fade's derivative: 6t - 6t^2 (cubic) or 30t^2 (t - 1)^2 (quintic).
double fadeDerivative(Fade fade, double t);

// Where octave k samples: the lattice point of L^k p + k * kOctaveShift,
// computed so that a shift of the cell by the period changes nothing but the
// (reduced) cell (docs/shaping.md "Octaves").
LatticePoint octavePoint(const Variant& variant, const LatticePoint& point, int octave);

// The fractal stage: noise (fractal none), fBm, turbulence or ridged, with
// its gradient.
ValueGradient fractal(const Variant& variant, const LatticePoint& point);

// Wood or marble colour, each component in [0, 1].
glm::dvec3 pattern(const Variant& variant, const LatticePoint& point);

// What a render or eval writes for the point: outputChannels(variant.shaping,
// variant.dim) values (Y; R, G, B; or Y, dY/dx, ...).
struct Sample {
  std::array<double, 5> channels{};
  int count = 1;
};
Sample sample(const Variant& variant, const LatticePoint& point);

// The shift between successive octaves, in lattice units, on every axis:
// near 0.618 (the golden ratio's fraction), 0.7549 and 0.5698 (the plastic
// number's 1/rho and 1/rho^2, Roberts' R2 sequence) and 0.382, so no two
// octaves share lattice rows, columns or layers (a shift along x alone left
// every octave's rows at integer y: fBm showed lines there, docs/shaping.md
// "Octaves"); dyadic (n/4096), so k * shift is exact in float and the GPU
// adds the same numbers.
inline constexpr std::array<double, 4> kOctaveShift{2531.0 / 4096.0, 3092.0 / 4096.0,
                                                    2334.0 / 4096.0, 1564.0 / 4096.0};

}  // namespace noisegen::ref
