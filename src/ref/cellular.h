// CPU reference of cellular (Worley) noise (docs/variants.md "cellular"):
// one feature point per lattice cell, placed by the hash, and the distances
// from a point to the nearest two of them. The search is exact: it visits
// the cells ring by ring (Chebyshev rings of the cell offsets) and stops when
// no unvisited cell can hold a point nearer than the feature it returns.
// Double precision, written from the page independently of templates/cellular/.
#pragma once

#include <glm/vec4.hpp>

#include "ref/reference.h"
#include "ref/shaped.h"
#include "variant/variant.h"

namespace noisegen::ref {

// The feature point of the cell whose hashed coordinates are `cell` (already
// reduced by the --period), as its position inside the cell, each coordinate
// in [0.5 - jitter/2, 0.5 + jitter/2], and the cell's value in [-1, 1].
struct CellFeature {
  glm::dvec4 point{0.0};
  double value = 0.0;
};
CellFeature cellularFeature(const Variant& variant, const glm::ivec4& cell);

// The distance of displacement d in the variant's metric (squared: the
// square of the euclidean distance).
double cellularDistance(const Variant& variant, const glm::dvec4& d);

struct CellularSearch {
  double f1 = 0.0;  // in the metric
  double f2 = 0.0;
  double value = 0.0;  // the nearest point's cell value
  // Point minus feature point, for the nearest and second-nearest.
  glm::dvec4 nearest{0.0};
  glm::dvec4 second{0.0};
  int rings = 0;  // the last ring visited
};
// The search around `point` (its cell reduced by the period, if any), up to
// ring `ringLimit` (-1: cellularRingCap, which makes it exact except for the
// ashima point set, whose cap is webgl-noise's window).
CellularSearch cellularSearch(const Variant& variant, const LatticePoint& point,
                              int ringLimit = -1);

// A lower bound, in the metric's distance, on how near a point of any cell
// outside rings 0..r can be: r + (1 - jitter) / 2 + min_i min(f_i, 1 - f_i)
// (docs/variants.md "cellular", the ring lemma).
double ringBound(const Variant& variant, const LatticePoint& point, int r);

// The largest ring a search can need: the first r with
// r + (1 - jitter) / 2 >= the bound on F2 below; 1 for the ashima point set
// (webgl-noise's 3x3 / 3x3x3 window, not exact).
int cellularRingCap(const Variant& variant);

// A proven bound on F2 (so on F1 and F2 - F1) in the variant's metric; 1
// for the cell value.
double cellularBound(const Variant& variant);

double cellularNoise(const Variant& variant, const LatticePoint& point);
// The feature and its gradient: F1's is the metric's gradient at the
// displacement from the nearest point (euclidean: the unit vector from it),
// F2's likewise with the second; the cell value's is 0.
ValueGradient cellularLatticeNoise(const Variant& variant, const LatticePoint& point);

}  // namespace noisegen::ref
