// How far a float GPU evaluation may lie from the double CPU reference.
#pragma once

#include <cmath>

namespace noisegen::testing {

// Float evaluation against the double reference, with eps = 2^-24:
// - each corner term sums n products of |g| <= 1 and |f - c| <= 1: <= 2n eps;
//   the 2^n - 1 lerps add about one rounding of magnitude n each;
// - the quintic fade's inner polynomial passes through magnitudes up to 15,
//   so fade(t) carries up to about 50 eps, and it multiplies (b - a), which
//   is at most 2n, at each of the n interpolation levels: 100 n^2 eps.
// Total 4n (2^n + 2n) eps + 100 n^2 eps: 7e-6 in 1D, 6e-5 in 3D. The values
// actually measured (about 2e-6 at worst) are printed with each test.
inline double toleranceFor(int dim) {
  const double eps = std::ldexp(1.0, -24);
  return eps * (4.0 * dim * (std::ldexp(1.0, dim) + 2.0 * dim) + 100.0 * dim * dim);
}

}  // namespace noisegen::testing
