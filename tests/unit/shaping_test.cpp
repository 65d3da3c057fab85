// The shaped variants on the CPU (docs/shaping.md): names and validation,
// fractal sums, tiling periods, analytic derivatives against finite
// differences, seed independence.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "ref/reference.h"
#include "ref/shaped.h"
#include "variant/registry.h"
#include "variant/variant.h"

namespace noisegen::ref {
namespace {

// Uniform doubles by an explicit formula (std::uniform_real_distribution
// differs between standard libraries; the printed figures should not).
class Sampler {
 public:
  explicit Sampler(std::uint64_t seed) : engine_(seed) {}
  double uniform(double low, double high) {
    return low + (high - low) * static_cast<double>(engine_() >> 11) * 0x1.0p-53;
  }
  glm::dvec4 point(int dim, double extent) {
    glm::dvec4 p{0.0};
    for (int i = 0; i < dim; ++i) p[i] = uniform(-extent, extent);
    return p;
  }

 private:
  std::mt19937_64 engine_;
};

Variant makeVariant(int dim, Gradient gradient, Hash hashKind, Fade fadeKind) {
  Variant variant;
  variant.dim = dim;
  variant.gradient = gradient;
  variant.hash = hashKind;
  variant.fade = fadeKind;
  return variant;
}

Variant withFractal(Variant variant, Fractal fractalKind, int octaves, double lacunarity = 2.0,
                    double gain = 0.5) {
  variant.shaping.fractal = fractalKind;
  variant.shaping.octaves = octaves;
  variant.shaping.lacunarity = lacunarity;
  variant.shaping.gain = gain;
  return variant;
}

Variant withPeriod(Variant variant, int period) {
  for (int axis = 0; axis < variant.dim; ++axis)
    variant.shaping.period[static_cast<std::size_t>(axis)] = period;
  return variant;
}

// ------------------------------------------------------------- names

TEST(ShapedName, PlainNamesAreUnchanged) {
  EXPECT_EQ(canonicalName(Variant{}), "d3-corner-mod61-quintic-compute");
  EXPECT_FALSE(isShaped(Variant{}.shaping));
}

TEST(ShapedName, ParsesBackExactly) {
  std::vector<Variant> variants;
  Variant base;
  variants.push_back(withFractal(base, Fractal::fbm, 6));
  variants.push_back(withFractal(base, Fractal::turbulence, 16, 1.9, 0.35));
  variants.push_back(withFractal(base, Fractal::ridged, 1, 3.0, 1.0));
  Variant wood = withFractal(base, Fractal::fbm, 3);
  wood.shaping.pattern = Pattern::wood;
  wood.shaping.frequency = 4;
  wood.shaping.strength = 0.5;
  variants.push_back(wood);
  Variant periodic = withPeriod(base, 16);
  periodic.seed = 7;
  variants.push_back(periodic);
  Variant axes = base;
  axes.shaping.period = {8, 16, 61, 0};
  axes.shaping.derivatives = true;
  variants.push_back(axes);
  Variant marble4 = base;
  marble4.dim = 4;
  marble4.hash = Hash::pcg;
  marble4.shaping.pattern = Pattern::marble;
  marble4.shaping.frequency = 0.00001;
  marble4.shaping.strength = 0;
  variants.push_back(marble4);
  for (const Variant& variant : variants) {
    ASSERT_TRUE(validate(variant).ok())
        << canonicalName(variant) << ": " << validate(variant).error().message;
    const std::string name = canonicalName(variant);
    auto parsed = parseVariant(name);
    ASSERT_TRUE(parsed.ok()) << name << ": " << parsed.error().message;
    EXPECT_EQ(*parsed, variant) << name;
    EXPECT_EQ(canonicalName(*parsed), name);
  }
  EXPECT_EQ(canonicalName(variants[0]), "d3-corner-mod61-quintic-compute-fbm-o6-l2-g0.5");
  EXPECT_EQ(canonicalName(variants[4]), "d3-corner-mod61-quintic-compute-s7-p16");
  EXPECT_EQ(canonicalName(variants[5]), "d3-corner-mod61-quintic-compute-p8x16x61-deriv");
}

TEST(ShapedName, RejectsNonCanonicalSpellings) {
  for (const char* name :
       {"d3-corner-mod61-quintic-compute-fbm", "d3-corner-mod61-quintic-compute-fbm-o4-l2.0-g0.5",
        "d3-corner-mod61-quintic-compute-fbm-o04-l2-g0.5",
        "d3-corner-mod61-quintic-compute-p16x16x16", "d3-corner-mod61-quintic-compute-p16x16",
        "d3-corner-mod61-quintic-compute-deriv-p16", "d3-corner-mod61-quintic-compute-p16-s7",
        "d3-corner-mod61-quintic-compute-bogus", "d3-corner-mod61-quintic-compute-fbm-o17-l2-g0.5",
        "d3-corner-mod61-quintic-compute-p62"}) {
    auto parsed = parseVariant(name);
    EXPECT_FALSE(parsed.ok()) << name;
    if (!parsed.ok()) {
      EXPECT_NE(parsed.error().message.find("{spec}"), std::string::npos);
    }
  }
}

// The library names the field ({octaves}); front ends spell it (--octaves).
TEST(ShapedValidate, NamesTheFieldAndTheRange) {
  const auto message = [](const Variant& variant) {
    const Status status = validate(variant);
    return status.ok() ? std::string("ok") : status.error().message;
  };
  Variant base;
  EXPECT_EQ(message(withFractal(base, Fractal::fbm, 0)), "{octaves} 0: must be 1 to 16");
  EXPECT_EQ(message(withFractal(base, Fractal::fbm, 17)), "{octaves} 17: must be 1 to 16");
  EXPECT_EQ(message(withFractal(base, Fractal::fbm, 4, 0.5)), "{lacunarity} 0.5: must be 1 to 16");
  EXPECT_EQ(message(withFractal(base, Fractal::fbm, 4, 2, 0)),
            "{gain} 0: must be greater than 0 and at most 1");
  EXPECT_EQ(message(withPeriod(base, 62)), "{period} 62: must be 1 to 61 for hash 'mod61'");
  Variant mod289 = base;
  mod289.hash = Hash::mod289;
  EXPECT_EQ(message(withPeriod(mod289, 289)), "ok");
  EXPECT_EQ(message(withPeriod(mod289, 290)), "{period} 290: must be 1 to 289 for hash 'mod289'");
  Variant pcg = base;
  pcg.hash = Hash::pcg;
  EXPECT_EQ(message(withPeriod(pcg, 65536)), "ok");
  EXPECT_EQ(message(withPeriod(pcg, 65537)), "{period} 65537: must be 1 to 65536 for hash 'pcg'");
  EXPECT_EQ(message(withPeriod(withFractal(base, Fractal::fbm, 3, 2.5), 16)),
            "{period}: a fractal sum tiles only with an integer {lacunarity} (got 2.5)");
  Variant both = base;
  both.shaping.pattern = Pattern::wood;
  both.shaping.frequency = 1;
  both.shaping.derivatives = true;
  EXPECT_EQ(message(both), "{derivatives}: not available with {pattern} (a pattern is a colour)");
}

// ------------------------------------------------------------- the lattice

TEST(ShapedLattice, WithoutPeriodIsTheNoiseExactly) {
  Sampler sampler(1);
  for (const Variant& variant : allVariants()) {
    for (int i = 0; i < 200; ++i) {
      const LatticePoint point = splitPoint(sampler.point(variant.dim, 300));
      ASSERT_EQ(latticeNoise(variant, point).value, noise(variant, point))
          << canonicalName(variant);
    }
  }
}

TEST(ShapedFractal, OneOctaveIsTheNoiseAndItsShapes) {
  Sampler sampler(2);
  for (const Variant& variant : allVariants()) {
    for (int i = 0; i < 100; ++i) {
      const LatticePoint point = splitPoint(sampler.point(variant.dim, 1e4));
      const double n = noise(variant, point);
      ASSERT_EQ(fractal(withFractal(variant, Fractal::fbm, 1), point).value, n);
      ASSERT_EQ(fractal(withFractal(variant, Fractal::turbulence, 1), point).value, std::abs(n));
      const double ridge = 1.0 - std::min(std::abs(n), 1.0);
      ASSERT_EQ(fractal(withFractal(variant, Fractal::ridged, 1), point).value, ridge * ridge);
    }
  }
}

// Octave k samples L^k p + k * shift: the integer recursion agrees with
// the direct formula (mod the cell modulus) for integer lacunarity.
TEST(ShapedFractal, OctavePointIsTheScaledPoint) {
  Sampler sampler(3);
  for (int lacunarity : {2, 3, 5}) {
    Variant variant = withFractal(makeVariant(3, Gradient::corner, Hash::pcg, Fade::quintic),
                                  Fractal::fbm, 8, lacunarity);
    for (int i = 0; i < 1000; ++i) {
      const glm::dvec4 p = sampler.point(3, 4);
      const LatticePoint point = splitPoint(p);
      double scale = 1.0;
      for (int k = 0; k < 8; ++k, scale *= lacunarity) {
        const LatticePoint octave = octavePoint(variant, point, k);
        for (int axis = 0; axis < 3; ++axis) {
          const double expected = scale * p[axis] + k * kOctaveShift[std::size_t(axis)];
          const double got = octave.cell[axis] + octave.frac[axis];
          ASSERT_NEAR(got, expected, 1e-9 * std::max(1.0, std::abs(expected)))
              << "L " << lacunarity << " octave " << k << " axis " << axis;
          ASSERT_GE(octave.frac[axis], 0.0);
          ASSERT_LT(octave.frac[axis], 1.0);
        }
      }
    }
  }
}

TEST(ShapedFractal, RangesAreTheDocumentedOnes) {
  Sampler sampler(4);
  for (int dim = 1; dim <= 4; ++dim) {
    const Variant base = makeVariant(dim, Gradient::corner, Hash::mod289, Fade::quintic);
    double lowest[3] = {1e9, 1e9, 1e9}, highest[3] = {-1e9, -1e9, -1e9};
    for (int i = 0; i < 20000; ++i) {
      const LatticePoint point = splitPoint(sampler.point(dim, 100));
      const Fractal kinds[3] = {Fractal::fbm, Fractal::turbulence, Fractal::ridged};
      for (int f = 0; f < 3; ++f) {
        const double v = fractal(withFractal(base, kinds[f], 6), point).value;
        lowest[f] = std::min(lowest[f], v);
        highest[f] = std::max(highest[f], v);
      }
    }
    EXPECT_GE(lowest[0], -dim);
    EXPECT_LE(highest[0], dim);
    EXPECT_GE(lowest[1], 0.0);
    EXPECT_LE(highest[1], dim);
    EXPECT_GE(lowest[2], 0.0);
    EXPECT_LE(highest[2], 1.0);
    std::printf(
        "[ range    ] d%d corner mod289, 6 octaves: fbm [%.3f, %.3f], turbulence [%.3f, %.3f], "
        "ridged [%.3f, %.3f]\n",
        dim, lowest[0], highest[0], lowest[1], highest[1], lowest[2], highest[2]);
  }
}

TEST(ShapedPattern, ColoursStayInTheUnitCube) {
  Sampler sampler(5);
  for (Pattern kind : {Pattern::wood, Pattern::marble}) {
    Variant variant = withFractal(Variant{}, Fractal::turbulence, 5);
    variant.shaping.pattern = kind;
    variant.shaping.frequency = info(kind).defaultFrequency;
    variant.shaping.strength = info(kind).defaultStrength;
    double spread = 0.0;
    for (int i = 0; i < 5000; ++i) {
      const LatticePoint point = splitPoint(sampler.point(3, 8));
      const Sample s = sample(variant, point);
      ASSERT_EQ(s.count, 3);
      for (int c = 0; c < 3; ++c) {
        ASSERT_GE(s.channels[static_cast<std::size_t>(c)], 0.0);
        ASSERT_LE(s.channels[static_cast<std::size_t>(c)], 1.0);
      }
      spread = std::max(spread, s.channels[0]);
    }
    EXPECT_GT(spread, 0.8) << patternName(kind);
  }
}

// ------------------------------------------------------------- tiling

// noise(cell + P e_axis, frac) == noise(cell, frac) bit for bit.
int tileMismatches(const Variant& variant, int shift, int axis, int samples) {
  Sampler sampler(6);
  int mismatches = 0;
  for (int i = 0; i < samples; ++i) {
    const LatticePoint point = splitPoint(sampler.point(variant.dim, 500));
    LatticePoint shifted = point;
    shifted.cell[axis] += shift;
    if (sample(variant, shifted).channels != sample(variant, point).channels) ++mismatches;
  }
  return mismatches;
}

TEST(ShapedPeriod, RepeatsExactlyInEveryDimensionAndHash) {
  for (const HashInfo& hashInfo : hashes()) {
    for (int dim = 1; dim <= 4; ++dim) {
      for (int period : {1, 5, 16}) {
        Variant variant =
            withPeriod(makeVariant(dim, Gradient::corner, hashInfo.value, Fade::quintic), period);
        variant.seed = 3;
        variant.shaping.derivatives = true;
        for (int axis = 0; axis < dim; ++axis) {
          EXPECT_EQ(tileMismatches(variant, period, axis, 300), 0)
              << canonicalName(variant) << " axis " << axis;
          EXPECT_EQ(tileMismatches(variant, -7 * period, axis, 100), 0) << canonicalName(variant);
          if (period > 1) {
            EXPECT_GT(tileMismatches(variant, period - 1, axis, 300), 0) << canonicalName(variant);
          }
        }
      }
    }
  }
}

TEST(ShapedPeriod, FractalSumsWithIntegerLacunarityTile) {
  for (int lacunarity : {2, 3}) {
    for (Fractal kind : {Fractal::fbm, Fractal::turbulence, Fractal::ridged}) {
      for (int dim = 2; dim <= 4; ++dim) {
        const Variant variant =
            withPeriod(withFractal(makeVariant(dim, Gradient::edge, Hash::mod289, Fade::quintic),
                                   kind, 7, lacunarity),
                       12);
        for (int axis = 0; axis < dim; ++axis) {
          EXPECT_EQ(tileMismatches(variant, 12, axis, 200), 0) << canonicalName(variant);
          EXPECT_GT(tileMismatches(variant, 11, axis, 200), 0) << canonicalName(variant);
        }
      }
    }
  }
}

TEST(ShapedPeriod, TheHashPeriodChangesNothing) {
  Sampler sampler(7);
  for (const Hash hashKind : {Hash::perm, Hash::mod61, Hash::mod289}) {
    const Variant plain = makeVariant(3, Gradient::corner, hashKind, Fade::quintic);
    const Variant tiled = withPeriod(plain, info(hashKind).period);
    for (int i = 0; i < 1000; ++i) {
      const LatticePoint point = splitPoint(sampler.point(3, 1e5));
      ASSERT_EQ(latticeNoise(tiled, point).value, noise(plain, point)) << canonicalName(tiled);
    }
  }
}

// ------------------------------------------------------------- derivatives

struct DifferenceError {
  double maxAbs = 0.0;    // max |analytic - central difference| over all components
  double maxScale = 0.0;  // max |gradient| seen, for context
  int compared = 0;
  int skipped = 0;  // points with a kink (|n| = 0 or 1 of an octave) inside the stencil
};

// Central differences (f(p + h e_i) - f(p - h e_i)) / 2h against the analytic
// gradient at `count` random points. For turbulence and ridged, points whose
// forward and backward differences disagree by more than `kinkTolerance`
// straddle a kink (|n_k| = 0, or 1 for ridged) and are skipped.
DifferenceError compareToDifferences(const Variant& variant, int count, double extent, double h,
                                     double kinkTolerance, std::uint64_t seed) {
  Sampler sampler(seed);
  DifferenceError out;
  for (int i = 0; i < count; ++i) {
    const glm::dvec4 p = sampler.point(variant.dim, extent);
    const ValueGradient analytic = fractal(variant, splitPoint(p));
    double worst = 0.0;
    bool kink = false;
    for (int axis = 0; axis < variant.dim; ++axis) {
      glm::dvec4 step{0.0};
      step[axis] = h;
      const double ahead = fractal(variant, splitPoint(p + step)).value;
      const double behind = fractal(variant, splitPoint(p - step)).value;
      const double here = analytic.value;
      const double forward = (ahead - here) / h, backward = (here - behind) / h;
      if (std::abs(forward - backward) > kinkTolerance) kink = true;
      worst = std::max(worst, std::abs((ahead - behind) / (2 * h) - analytic.gradient[axis]));
      out.maxScale = std::max(out.maxScale, std::abs(analytic.gradient[axis]));
    }
    if (kink) {
      ++out.skipped;
      continue;
    }
    out.maxAbs = std::max(out.maxAbs, worst);
    ++out.compared;
  }
  return out;
}

// Every gradient set, dimension and fade, 10,000 random points each.
// h = 1e-5: truncation h^2 |f'''| / 6 and rounding 1e-16 / h are both near
// 1e-10 where the noise is smooth; the cubic fade's second derivative jumps at
// cell faces, where the error becomes O(h) (about 12 h at worst).
TEST(ShapedDerivatives, NoiseGradientMatchesCentralDifferences) {
  for (const Fade fadeKind : {Fade::cubic, Fade::quintic}) {
    for (const Gradient gradientKind : {Gradient::sphere, Gradient::edge, Gradient::corner}) {
      for (const Hash hashKind : {Hash::perm, Hash::mod289, Hash::pcg}) {
        for (int dim = 1; dim <= 4; ++dim) {
          Variant variant = makeVariant(dim, gradientKind, hashKind, fadeKind);
          variant.shaping.derivatives = true;
          const DifferenceError e = compareToDifferences(variant, 10000, 50, 1e-5, 1e9, 11);
          EXPECT_EQ(e.compared, 10000);
          EXPECT_LT(e.maxAbs, fadeKind == Fade::cubic ? 2e-4 : 1e-7) << canonicalName(variant);
          if (hashKind == Hash::pcg) {
            std::printf("[ fd       ] %-42s max |analytic - central| = %.2e (max |grad| %.2f)\n",
                        canonicalName(variant).c_str(), e.maxAbs, e.maxScale);
          }
        }
      }
    }
  }
}

TEST(ShapedDerivatives, FractalGradientsMatchCentralDifferences) {
  for (const Fade fadeKind : {Fade::cubic, Fade::quintic}) {
    for (const Fractal kind : {Fractal::fbm, Fractal::turbulence, Fractal::ridged}) {
      for (int dim : {2, 3}) {
        Variant variant = withFractal(makeVariant(dim, Gradient::corner, Hash::mod289, fadeKind),
                                      kind, 5, 2.0, 0.5);
        variant.shaping.derivatives = true;
        // Octave 4 runs at 16x: its third derivative is 16^3 times larger.
        const DifferenceError e = compareToDifferences(variant, 10000, 20, 1e-6, 1e-2, 12);
        EXPECT_GE(e.compared, 9500) << canonicalName(variant);
        EXPECT_LT(e.maxAbs, fadeKind == Fade::cubic ? 1e-3 : 1e-5) << canonicalName(variant);
        std::printf(
            "[ fd       ] %-52s max |analytic - central| = %.2e over %d points (%d at kinks)\n",
            canonicalName(variant).c_str(), e.maxAbs, e.compared, e.skipped);
      }
    }
  }
}

// ------------------------------------------------------------- seeds

// The variant at `seed` over the same 10^6 points every time.
std::vector<double> seededField(const Variant& base, std::uint32_t seed, int samples) {
  Variant variant = base;
  variant.seed = seed;
  Sampler sampler(0xc0ffee);
  std::vector<double> values(static_cast<std::size_t>(samples));
  for (double& value : values) value = noise(variant, splitPoint(sampler.point(base.dim, 1e4)));
  return values;
}

double correlation(const std::vector<double>& x, const std::vector<double>& y) {
  double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sa += x[i];
    sb += y[i];
    saa += x[i] * x[i];
    sbb += y[i] * y[i];
    sab += x[i] * y[i];
  }
  const double n = static_cast<double>(x.size());
  const double covariance = sab / n - (sa / n) * (sb / n);
  return covariance / std::sqrt((saa / n - (sa / n) * (sa / n)) * (sbb / n - (sb / n) * (sb / n)));
}

// Pearson correlation of the same variant at two seeds over the same 10^6
// points uniform in +-1e4. 10^6 samples give a sampling error of
// 1/sqrt(10^6) = 0.001 for truly independent fields; the bound 0.01 is ten of
// those, met by mod289 and pcg. perm and mod61 are held to 0.05, what they
// give: perm's seed is one more lookup in the same 256-entry table, and
// mod61's seeds take 61 values, with s and 61 - s coinciding below 4D.
// Measured: docs/shaping.md.
TEST(Seeds, DifferentSeedsAreUncorrelated) {
  constexpr int kSamples = 1000000;
  for (const HashInfo& hashInfo : hashes()) {
    const Variant base = makeVariant(3, Gradient::corner, hashInfo.value, Fade::quintic);
    const std::vector<std::uint32_t> seeds{0, 1, 2, 12345};
    std::vector<std::vector<double>> fields;
    for (std::uint32_t seed : seeds) fields.push_back(seededField(base, seed, kSamples));
    double worst = 0.0;
    for (const auto& [a, b] : {std::pair<std::size_t, std::size_t>{0, 1}, {0, 2}, {1, 3}}) {
      const double r = correlation(fields[a], fields[b]);
      worst = std::max(worst, std::abs(r));
      std::printf("[ seeds    ] %-7s seeds %u vs %u: r = %+.5f over %d samples\n",
                  std::string(hashInfo.name).c_str(), seeds[a], seeds[b], r, kSamples);
      RecordProperty(std::string(hashInfo.name) + "_r_" + std::to_string(seeds[a]) + "_" +
                         std::to_string(seeds[b]),
                     std::to_string(r));
    }
    const bool weak = hashInfo.value == Hash::mod61 || hashInfo.value == Hash::perm;
    EXPECT_LT(worst, weak ? 0.05 : 0.01) << hashInfo.name;
  }
}

// The slice property under random seeds, for every hash that has it. Fractal
// sums do not keep it: their octaves are shifted on every axis, the last one
// included (docs/shaping.md "Octaves").
TEST(Seeds, EverySeedKeepsTheSliceProperty) {
  std::mt19937 seeds(99);
  Sampler sampler(8);
  for (const HashInfo& hashInfo : hashes()) {
    for (int n = 1; n + 1 <= hashInfo.sliceMaxDim; ++n) {
      for (int trial = 0; trial < 20; ++trial) {
        Variant lower = makeVariant(n, Gradient::corner, hashInfo.value, Fade::quintic);
        lower.seed = static_cast<std::uint32_t>(seeds());
        Variant higher = lower;
        higher.dim = n + 1;
        for (int i = 0; i < 200; ++i) {
          const glm::dvec4 p = sampler.point(n, 1e3);
          ASSERT_EQ(fractal(lower, splitPoint(p)).value, fractal(higher, splitPoint(p)).value)
              << canonicalName(lower) << " vs " << canonicalName(higher);
        }
      }
    }
  }
}

}  // namespace
}  // namespace noisegen::ref
