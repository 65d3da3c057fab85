// The premise that lets the simplex render drop its corners' intervals
// (NG_KERNEL_ENDS_WITH_SIMPLICES in templates/simplex/render.comp): on
// Perlin's skewed simplex grid, every lattice point that is not a corner of
// the simplex around p lies at squared distance 0.5 or more from p in
// 2D-4D, so a kernel max(0.5 - |d|^2, 0)^4 is 0 outside its corner's
// simplices; Gustavson's r^2 = 0.6 (3D, 4D) reaches past them, so those
// variants keep the intervals. Written from the grid's definition, apart
// from src/ref/simplex.cpp and the templates.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>

namespace noisegen {
namespace {

using Point = std::array<double, 4>;
using Lattice = std::array<int, 4>;

// The smallest |p - unskew(V)|^2 over lattice points V near p that are not
// corners of the simplex around p (n dimensions).
double nearestOtherPoint(int n, const Point& p) {
  const double skew = (std::sqrt(n + 1.0) - 1.0) / n;
  const double unskew = (1.0 - 1.0 / std::sqrt(n + 1.0)) / n;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) sum += p[i];
  Lattice cell{};
  Point u{};
  for (int i = 0; i < n; ++i) {
    const double s = p[i] + skew * sum;
    cell[i] = static_cast<int>(std::floor(s));
    u[i] = s - cell[i];
  }
  // The corners: the cell, then one step along each axis in order of the
  // skewed offsets, largest first.
  std::array<int, 4> order{0, 1, 2, 3};
  std::sort(order.begin(), order.begin() + n, [&](int a, int b) { return u[a] > u[b]; });
  std::array<Lattice, 5> corners{};
  corners[0] = cell;
  for (int m = 0; m < n; ++m) {
    corners[m + 1] = corners[m];
    corners[m + 1][order[m]] += 1;
  }
  double nearest = 1e30;
  Lattice offset{};
  const int span = 6;  // offsets -2 .. 3 on each axis
  int count = 1;
  for (int i = 0; i < n; ++i) count *= span;
  for (int index = 0; index < count; ++index) {
    Lattice v{};
    int rest = index;
    int vertexSum = 0;
    for (int i = 0; i < n; ++i) {
      offset[i] = rest % span - 2;
      rest /= span;
      v[i] = cell[i] + offset[i];
      vertexSum += v[i];
    }
    const bool corner = std::any_of(
        corners.begin(), corners.begin() + n + 1,
        [&](const Lattice& c) { return std::equal(c.begin(), c.begin() + n, v.begin()); });
    if (corner) continue;
    double squared = 0.0;
    for (int i = 0; i < n; ++i) {
      const double d = p[i] - (v[i] - unskew * vertexSum);
      squared += d * d;
    }
    nearest = std::min(nearest, squared);
  }
  return nearest;
}

TEST(SimplexStar, OtherLatticePointsAreAtLeastHalfAwayAndSomeNearerThan06) {
  std::mt19937_64 random(20261221);
  std::uniform_real_distribution<double> coordinate(-40.0, 40.0);
  for (int n = 2; n <= 4; ++n) {
    double nearest = 1e30;
    for (int trial = 0; trial < 20000; ++trial) {
      Point p{};
      for (int i = 0; i < n; ++i) p[i] = coordinate(random);
      nearest = std::min(nearest, nearestOtherPoint(n, p));
    }
    // No other lattice point inside the radius-sqrt(0.5) ball: a kernel of
    // r^2 = 0.5 adds nothing outside its corner's simplices.
    EXPECT_GE(nearest, 0.5 - 1e-9) << n << "D";
    // And the bound is close to tight: r^2 = 0.6 reaches other corners'
    // simplices, so Gustavson's 3D and 4D kernels need the intervals.
    EXPECT_LT(nearest, 0.6) << n << "D";
    std::printf("%dD: nearest lattice point outside the simplex: |d|^2 = %.4f\n", n, nearest);
  }
}

}  // namespace
}  // namespace noisegen
