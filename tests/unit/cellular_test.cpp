// Cellular noise's CPU reference (docs/variants.md "cellular"): its ring
// search against a brute-force search over every cell within the proven
// ring cap, its analytic gradient against central differences, exact
// tiling with --period, and the canonical names and refusals.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "ref/cellular.h"
#include "variant/registry.h"

namespace noisegen {
namespace {

Variant cellular(int dim, Metric metric, double jitter, Hash hash = Hash::pcg4d) {
  Variant v;
  v.family = Family::cellular;
  v.gradient = Gradient::worley;
  v.fade = kUnusedFade;
  v.hash = hash;
  v.dim = dim;
  v.cellular.metric = metric;
  v.cellular.jitter = jitter;
  return v;
}

ref::LatticePoint randomPoint(std::mt19937& rng, int dim) {
  std::uniform_real_distribution<double> where(-50.0, 50.0);
  glm::dvec4 p{0.0};
  for (int i = 0; i < dim; ++i) p[i] = where(rng);
  return ref::splitPoint(p);
}

// The feature points of every cell of a box, computed once, so that a
// brute-force search over many points costs only its distances.
class FeatureBox {
 public:
  FeatureBox(const Variant& variant, int low, int side)
      : variant_(variant), low_(low), side_(side) {
    int count = 1;
    for (int i = 0; i < variant.dim; ++i) count *= side;
    features_.resize(std::size_t(count));
    for (int index = 0; index < count; ++index) {
      glm::ivec4 cell{0};
      int rest = index;
      for (int i = 0; i < variant.dim; ++i) {
        cell[i] = low + rest % side;
        rest /= side;
      }
      features_[std::size_t(index)] = ref::cellularFeature(variant, cell);
    }
  }
  const ref::CellFeature& at(const glm::ivec4& cell) const {
    int index = 0;
    for (int i = variant_.dim - 1; i >= 0; --i) index = index * side_ + (cell[i] - low_);
    return features_[std::size_t(index)];
  }

 private:
  Variant variant_;
  int low_;
  int side_;
  std::vector<ref::CellFeature> features_;
};

// Every cell of the cube of radius `radius` around the point's cell.
std::pair<double, double> bruteForce(const Variant& variant, const FeatureBox& box,
                                     const ref::LatticePoint& point, int radius) {
  double f1 = std::numeric_limits<double>::infinity(), f2 = f1;
  const int side = 2 * radius + 1;
  int count = 1;
  for (int i = 0; i < variant.dim; ++i) count *= side;
  for (int index = 0; index < count; ++index) {
    glm::ivec4 offset{0}, cell{0};
    glm::dvec4 d{0.0};
    int rest = index;
    for (int i = 0; i < variant.dim; ++i) {
      offset[i] = rest % side - radius;
      rest /= side;
      cell[i] = point.cell[i] + offset[i];
    }
    const ref::CellFeature& feature = box.at(cell);
    for (int i = 0; i < variant.dim; ++i) d[i] = point.frac[i] - (offset[i] + feature.point[i]);
    const double distance = ref::cellularDistance(variant, d);
    f2 = std::min(f2, std::max(f1, distance));
    f1 = std::min(f1, distance);
  }
  return {f1, f2};
}

// Points uniform in [0, side)^dim: their cells and every cell within
// `radius` of them lie in the FeatureBox(variant, -radius, side + 2 radius).
ref::LatticePoint pointInBox(std::mt19937& rng, int dim, int side) {
  std::uniform_real_distribution<double> where(0.0, side);
  glm::dvec4 p{0.0};
  for (int i = 0; i < dim; ++i) p[i] = where(rng);
  return ref::splitPoint(p);
}

// Cells per side of the box the brute-force points fill.
int boxSide(int dim) { return dim == 2 ? 200 : dim == 3 ? 24 : 8; }

// 10^5 points of the default 3D variant (in 24^3 cells), and fewer of every other dimension,
// metric and jitter: the ring search returns exactly what a search of every
// cell within the cap returns, and some of the points needed ring 2 or more
// (where a fixed 3^d search would have been wrong or only lucky).
TEST(Cellular, RingSearchEqualsBruteForce) {
  struct Case {
    int dim;
    Metric metric;
    double jitter;
    int points;
  };
  const Case cases[] = {
      {3, Metric::euclidean, 1.0, 100000}, {2, Metric::euclidean, 1.0, 20000},
      {4, Metric::euclidean, 1.0, 1000},   {3, Metric::squared, 1.0, 3000},
      {3, Metric::manhattan, 1.0, 1000},   {3, Metric::chebyshev, 1.0, 3000},
      {2, Metric::manhattan, 1.0, 5000},   {2, Metric::chebyshev, 0.5, 5000},
      {3, Metric::euclidean, 0.5, 5000},   {4, Metric::chebyshev, 1.0, 300},
      {4, Metric::manhattan, 0.7, 200},
  };
  std::mt19937 rng(14);
  for (const Case& c : cases) {
    Variant variant = cellular(c.dim, c.metric, c.jitter);
    variant.cellular.feature = Feature::f2;
    const int cap = ref::cellularRingCap(variant);
    const int side = boxSide(c.dim);
    const FeatureBox box(variant, -cap, side + 2 * cap);
    int farther = 0;
    for (int n = 0; n < c.points; ++n) {
      const ref::LatticePoint point = pointInBox(rng, c.dim, side);
      const ref::CellularSearch s = ref::cellularSearch(variant, point);
      const auto [f1, f2] = bruteForce(variant, box, point, cap);
      ASSERT_EQ(s.f1, f1) << canonicalName(variant) << " point " << n;
      ASSERT_EQ(s.f2, f2) << canonicalName(variant) << " point " << n;
      if (s.rings >= 2) ++farther;
    }
    if (c.points >= 100000) {
      EXPECT_GT(farther, 0) << canonicalName(variant) << ": no point needed ring 2";
    }
    std::printf("%s: %d of %d points needed ring 2 or more\n", canonicalName(variant).c_str(),
                farther, c.points);
  }
}

// The small-range hashes and webgl-noise's points too.
TEST(Cellular, EveryPointSetEqualsBruteForce) {
  std::mt19937 rng(7);
  for (const Variant& base : allVariants()) {
    if (base.family != Family::cellular) continue;
    Variant variant = base;
    variant.cellular.feature = Feature::f2;
    const int cap = ref::cellularRingCap(variant);
    const int side = boxSide(variant.dim);
    const FeatureBox box(variant, -cap, side + 2 * cap);
    for (int n = 0; n < (variant.dim == 4 ? 100 : 1000); ++n) {
      const ref::LatticePoint point = pointInBox(rng, variant.dim, side);
      const ref::CellularSearch s = ref::cellularSearch(variant, point);
      const auto [f1, f2] = bruteForce(variant, box, point, cap);
      ASSERT_EQ(s.f1, f1) << canonicalName(variant);
      ASSERT_EQ(s.f2, f2) << canonicalName(variant);
    }
  }
}

// Feature points stay in their jittered box: the ring lemma's premise.
TEST(Cellular, PointsStayInTheirJitteredBox) {
  for (double jitter : {0.0, 0.3, 1.0}) {
    for (const Variant& base : allVariants()) {
      if (base.family != Family::cellular) continue;
      Variant variant = base;
      variant.cellular.jitter = jitter;
      for (int n = 0; n < 300; ++n) {
        const glm::ivec4 cell{n * 7 - 1000, n * 13 + 5, -n * 3, n};
        const ref::CellFeature f = ref::cellularFeature(variant, cell);
        for (int i = 0; i < variant.dim; ++i) {
          EXPECT_GE(f.point[i], 0.5 - jitter / 2 - 1e-12) << canonicalName(variant);
          EXPECT_LE(f.point[i], 0.5 + jitter / 2 + 1e-12) << canonicalName(variant);
        }
        EXPECT_GE(f.value, -1.0);
        EXPECT_LE(f.value, 1.0);
      }
    }
  }
}

// The gradient of F1 is the metric's gradient at the displacement from the
// nearest point (euclidean: a unit vector), F2's from the second nearest;
// checked against central differences away from the cell borders and the
// metrics' kinks, where the distance is not differentiable.
TEST(Cellular, GradientsMatchCentralDifferences) {
  std::mt19937 rng(3);
  const double h = 1e-6;
  for (int dim : {2, 3, 4}) {
    for (const MetricInfo& metric : metrics()) {
      for (Feature feature : {Feature::f1, Feature::f2, Feature::f2f1, Feature::cell}) {
        Variant variant = cellular(dim, metric.value, 0.9);
        variant.cellular.feature = feature;
        int checked = 0;
        for (int n = 0; n < 400; ++n) {
          const ref::LatticePoint point = randomPoint(rng, dim);
          Variant both = variant;
          both.cellular.feature = Feature::f2;
          const ref::CellularSearch s = ref::cellularSearch(both, point);
          if (s.f2 - s.f1 < 1e-3) continue;
          bool kink = false;
          for (const glm::dvec4& d : {s.nearest, s.second}) {
            double top = 0.0, next = 0.0;
            for (int i = 0; i < dim; ++i) {
              const double a = std::abs(d[i]);
              if (a < 1e-3) kink = true;
              next = std::max(next, std::min(top, a));
              top = std::max(top, a);
            }
            if (metric.value == Metric::chebyshev && top - next < 1e-3) kink = true;
          }
          if (kink && metric.value != Metric::euclidean && metric.value != Metric::squared)
            continue;
          const ref::ValueGradient vg = ref::cellularLatticeNoise(variant, point);
          for (int i = 0; i < dim; ++i) {
            ref::LatticePoint up = point, down = point;
            up.frac[i] += h;
            down.frac[i] -= h;
            const double numeric =
                (ref::cellularNoise(variant, up) - ref::cellularNoise(variant, down)) / (2 * h);
            EXPECT_NEAR(vg.gradient[i], numeric, 1e-5) << canonicalName(variant) << " axis " << i;
          }
          if (feature == Feature::f1 && metric.value == Metric::euclidean) {
            double length = 0.0;
            for (int i = 0; i < dim; ++i) length += vg.gradient[i] * vg.gradient[i];
            EXPECT_NEAR(length, 1.0, 1e-12);
          }
          ++checked;
        }
        EXPECT_GT(checked, 100) << canonicalName(variant);
      }
    }
  }
}

// With --period P the visited cells are hashed mod P: noise(p + P e_i) is
// noise(p) bit for bit.
TEST(Cellular, PeriodTilesExactly) {
  std::mt19937 rng(5);
  for (Hash hash : {Hash::pcg4d, Hash::mod61, Hash::mod289, Hash::perm}) {
    for (int dim : {2, 3, 4}) {
      Variant variant = cellular(dim, Metric::euclidean, 1.0, hash);
      variant.cellular.feature = Feature::f2f1;
      const int period = hash == Hash::mod61 ? 5 : 7;
      for (int i = 0; i < dim; ++i) variant.shaping.period[i] = period;
      for (int n = 0; n < 200; ++n) {
        const ref::LatticePoint point = randomPoint(rng, dim);
        const double value = ref::cellularLatticeNoise(variant, point).value;
        for (int axis = 0; axis < dim; ++axis) {
          ref::LatticePoint moved = point;
          moved.cell[axis] += period * (n % 3 - 1);
          EXPECT_EQ(ref::cellularLatticeNoise(variant, moved).value, value)
              << canonicalName(variant);
        }
      }
    }
  }
}

TEST(Cellular, NamesRoundTrip) {
  for (const char* name : {"d3-cellular-worley-pcg4d-f1-euclidean-compute",
                           "d2-cellular-ashima-mod289-f2-euclidean-compute",
                           "d4-cellular-worley-mod61-f2f1-manhattan-compute-j0.25-s9",
                           "d3-cellular-worley-perm-cell-chebyshev-compute-j0-fbm-o3-l2-g0.5",
                           "d2-cellular-worley-mod289-f1-squared-compute-p17-deriv"}) {
    auto variant = parseVariant(name);
    ASSERT_TRUE(variant.ok()) << name << ": " << variant.error().message;
    EXPECT_EQ(canonicalName(*variant), name);
  }
  auto variant = parseVariant("d4-cellular-worley-mod61-f2f1-manhattan-compute-j0.25-s9");
  ASSERT_TRUE(variant.ok());
  EXPECT_EQ(variant->cellular.jitter, 0.25);
  EXPECT_EQ(variant->cellular.feature, Feature::f2f1);
  EXPECT_EQ(variant->cellular.metric, Metric::manhattan);
  EXPECT_EQ(variant->seed, 9u);
}

TEST(Cellular, RefusalsNameTheReason) {
  const auto refused = [](const char* name, const char* words) {
    auto variant = parseVariant(name);
    ASSERT_FALSE(variant.ok()) << name;
    EXPECT_NE(variant.error().message.find(words), std::string::npos)
        << name << ": " << variant.error().message;
  };
  refused("d3-cellular-worley-pcg4d-f1-euclidean-compute-j1", "jitter suffix");
  refused("d3-cellular-worley-pcg4d-f1-euclidean-compute-j1.5", "jitter suffix");
  refused("d3-cellular-worley-pcg4d-f1-euclidean-compute-j0.50", "jitter suffix");
  refused("d3-cellular-worley-pcg-f1-euclidean-compute", "pcg4d");
  refused("d4-cellular-ashima-mod289-f1-euclidean-compute", "dim 2 to 3");
  refused("d3-cellular-ashima-mod61-f1-euclidean-compute", "289 values");
  refused("d3-cellular-worley-pcg4d-f3-euclidean-compute", "unknown feature");
  refused("d3-cellular-worley-pcg4d-f1-taxicab-compute", "unknown metric");
  refused("d3-cellular-worley-pcg4d-f1-euclidean-texture", "takes split compute");
  refused("d1-cellular-worley-pcg4d-f1-euclidean-compute", "dim 2 to 4");
  refused("d3-cellular-corner-pcg4d-f1-euclidean-compute", "takes the gradients worley");
  Variant other;
  other.cellular.jitter = 0.5;
  EXPECT_FALSE(validate(other).ok());
}

// Ring caps of docs/variants.md's table.
TEST(Cellular, RingCapsFollowTheBound) {
  EXPECT_EQ(ref::cellularRingCap(cellular(3, Metric::euclidean, 1.0)), 3);
  EXPECT_EQ(ref::cellularRingCap(cellular(2, Metric::chebyshev, 1.0)), 2);
  EXPECT_EQ(ref::cellularRingCap(cellular(4, Metric::manhattan, 1.0)), 5);
  EXPECT_EQ(ref::cellularRingCap(cellular(3, Metric::euclidean, 0.0)), 2);
}

}  // namespace
}  // namespace noisegen

namespace noisegen {
namespace {

// webgl-noise's 3x3 (2D) and 3x3x3 (3D) windows, which the ashima-cellular
// preset keeps, against the exact search: how often and how far they miss
// (docs/variants.md quotes these lines).
TEST(Cellular, AshimaWindowAgainstTheExactSearch) {
  std::mt19937 rng(289);
  for (int dim : {2, 3}) {
    for (Feature feature : {Feature::f1, Feature::f2}) {
      Variant variant =
          variantFromPreset(**findNamed(presets(), "ashima-cellular", "preset", "preset"), dim);
      variant.cellular.feature = feature;
      int missed = 0;
      double worst = 0.0;
      const int points = 100000;
      for (int n = 0; n < points; ++n) {
        const ref::LatticePoint point = randomPoint(rng, dim);
        const ref::CellularSearch window = ref::cellularSearch(variant, point);
        const ref::CellularSearch exact = ref::cellularSearch(variant, point, 4);
        const double a = feature == Feature::f1 ? window.f1 : window.f2;
        const double b = feature == Feature::f1 ? exact.f1 : exact.f2;
        ASSERT_GE(a, b);
        if (a > b) ++missed;
        worst = std::max(worst, a - b);
      }
      std::printf("ashima-cellular %dD %s: window misses at %d of %d points, max error %.4g\n", dim,
                  std::string(info(feature).name).c_str(), missed, points, worst);
    }
  }
}

}  // namespace
}  // namespace noisegen
