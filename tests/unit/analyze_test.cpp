// The analysis of noisegen analyze on synthetic inputs with known answers
// (docs/quality.md): a pure sine gives its frequency, its axis and its
// period; white noise a flat spectrum, anisotropy 1 and no period; a
// constant zero variance and no spectrum; and the same input gives the same
// numbers bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "analyze/analysis.h"
#include "analyze/report.h"

namespace noisegen::analyze {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;
constexpr int kSide = 256;
constexpr double kScale = 1.0 / 16.0;  // 16 pixels per lattice unit, Nyquist 8

// SplitMix64 mapped to [-1, 1): reproducible white noise.
struct White {
  std::uint64_t state;
  float next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return float(double(z >> 11) * 0x1.0p-53 * 2.0 - 1.0);
  }
};

// A sample whose slices and strips come from f(x, y) in lattice units.
template <typename F>
Sample sampleOf(F f, int slices = 2, int stripLength = 2048) {
  Sample s;
  s.width = kSide;
  s.height = kSide;
  s.scale = kScale;
  for (int k = 0; k < slices; ++k) {
    std::vector<float> values;
    for (int y = 0; y < kSide; ++y)
      for (int x = 0; x < kSide; ++x) values.push_back(float(f(x * kScale, y * kScale, k)));
    s.origins.push_back(glm::dvec4(0.0));
    s.slices.push_back(values);
    s.seedSlices.push_back(values);
  }
  for (int k = 0; k < 4; ++k) {
    std::vector<float> strip;
    for (int i = 0; i < stripLength; ++i) strip.push_back(float(f(i * kStripScale, 0.3 + k, 0)));
    s.stripsX.push_back(strip);
  }
  return s;
}

Analysis analyzed(const Sample& sample, double cutoff = 1.0) {
  auto a = analyzeSample(sample, cutoff);
  EXPECT_TRUE(a.ok()) << (a.ok() ? "" : a.error().message);
  return std::move(*a);
}

TEST(AnalyzeSine, PeakAtItsFrequencyAndEnergyOnTheAxis) {
  const double f0 = 0.5;  // cycles per lattice unit
  const Analysis a =
      analyzed(sampleOf([&](double x, double, int) { return std::sin(kTwoPi * f0 * x); }));
  const double ring = 1.0 / (kSide * kScale);
  ASSERT_TRUE(a.spectrum.peakFrequency && a.spectrum.medianFrequency);
  EXPECT_NEAR(*a.spectrum.peakFrequency, f0, ring);
  EXPECT_NEAR(*a.spectrum.medianFrequency, f0, ring);
  // All of a sine's energy lies in one octave, one that holds f0.
  EXPECT_GT(*a.spectrum.octaveFraction, 0.999);
  EXPECT_LE(*a.spectrum.octaveLow, f0);
  EXPECT_GT(2 * *a.spectrum.octaveLow, f0);
  // Every bit of energy lies below the cutoff 1, almost nothing above.
  EXPECT_LT(*a.spectrum.fractionAboveCutoff, 1e-3);
  // A sine along x is as axis-aligned as a field can be.
  EXPECT_GT(*a.spectrum.anisotropy, 100.0);
  // Variance of a sine of amplitude 1 is 1/2; its period 1 / f0.
  EXPECT_NEAR(a.values.variance, 0.5, 0.01);
  ASSERT_TRUE(a.periodX.period);
  EXPECT_NEAR(*a.periodX.period, 1 / f0, kStripScale);
  EXPECT_GT(a.periodX.correlation, 0.99);
}

TEST(AnalyzeSine, DiagonalSineIsAnisotropicTheOtherWay) {
  const double f0 = 0.75;
  const Analysis a = analyzed(sampleOf([&](double x, double y, int) {
    return std::sin(kTwoPi * f0 * (x + y) / std::numbers::sqrt2);
  }));
  EXPECT_LT(*a.spectrum.anisotropy, 0.01);
  EXPECT_NEAR(*a.spectrum.peakFrequency, f0, 2.0 / (kSide * kScale));
}

TEST(AnalyzeSine, EnergyAboveTheCutoffOfASineAboveIt) {
  const Analysis a =
      analyzed(sampleOf([](double x, double, int) { return std::sin(kTwoPi * 2.0 * x); }), 1.0);
  EXPECT_GT(*a.spectrum.fractionAboveCutoff, 0.999);
}

TEST(AnalyzeSine, OneDimensionalRowsGiveTheFrequencyWithoutAnisotropy) {
  Sample s = sampleOf([](double x, double, int) { return std::sin(kTwoPi * 0.25 * x); });
  s.rowsOnly = true;
  const Analysis a = analyzed(s);
  EXPECT_NEAR(*a.spectrum.peakFrequency, 0.25, 1.0 / (kSide * kScale));
  EXPECT_FALSE(a.spectrum.anisotropy.has_value());
  EXPECT_FALSE(a.latticeLines.rows.has_value());
}

TEST(AnalyzeWhiteNoise, FlatSpectrumIsotropicNoPeriod) {
  White white{12345};
  const Analysis a =
      analyzed(sampleOf([&](double, double, int) { return white.next(); }, 4), 0.5 * 0.5 / kScale);
  const auto& radial = a.spectrum.radial;
  ASSERT_GT(radial.size(), 100u);
  // Mean power per bin in the lower and upper halves of the rings agree.
  double low = 0, high = 0;
  const std::size_t half = radial.size() / 2;
  for (std::size_t i = 8; i < half; ++i) low += radial[i].power / double(half - 8);
  for (std::size_t i = half; i < radial.size(); ++i)
    high += radial[i].power / double(radial.size() - half);
  EXPECT_NEAR(low / high, 1.0, 0.05);
  // The power sums to the variance of uniform noise on [-1, 1): 1/3.
  EXPECT_NEAR(a.values.variance, 1.0 / 3.0, 0.01);
  EXPECT_NEAR(a.spectrum.totalPower, a.values.variance, 0.03);
  EXPECT_NEAR(*a.spectrum.anisotropy, 1.0, 0.05);
  // A flat spectrum puts the energy above half the Nyquist frequency in
  // proportion to the area of the square outside that circle: 1 - pi / 16.
  EXPECT_NEAR(*a.spectrum.fractionAboveCutoff, 1.0 - std::numbers::pi / 16, 0.02);
  // Inside the Nyquist circle energy grows with the ring's length: the best
  // octave is the top one, [N/2, N), with 3/4 of the disc's area.
  EXPECT_NEAR(*a.spectrum.octaveFraction, 0.75, 0.02);
  for (const LatticePeak& peak : a.spectrum.latticePeaks) EXPECT_NEAR(*peak.ratio, 1.0, 0.5);
  EXPECT_FALSE(a.periodX.period.has_value());
  EXPECT_LT(a.periodX.correlation, 0.1);
  ASSERT_TRUE(a.latticeLines.rows && a.latticeLines.columns);
  EXPECT_NEAR(*a.latticeLines.rows, 1.0, 0.1);
  EXPECT_NEAR(*a.latticeLines.columns, 1.0, 0.1);
  EXPECT_NEAR(*a.latticeLines.creaseRows, 1.0, 0.1);
  EXPECT_NEAR(*a.latticeLines.creaseColumns, 1.0, 0.1);
}

TEST(AnalyzeWhiteNoise, IndependentSeedsAreUncorrelated) {
  White a{1}, b{2};
  Sample s = sampleOf([&](double, double, int) { return a.next(); });
  for (auto& slice : s.seedSlices)
    for (float& v : slice) v = b.next();
  const Analysis r = analyzed(s);
  ASSERT_TRUE(r.seedCorrelation.defined);
  EXPECT_LT(std::abs(r.seedCorrelation.value), 5.0 / kSide);  // 5 sampling errors of 2 slices
  const Analysis same = analyzed(sampleOf([&](double, double, int) { return a.next(); }));
  EXPECT_DOUBLE_EQ(same.seedCorrelation.value, 1.0);
}

TEST(AnalyzeConstant, ZeroVarianceAndNoSpectrum) {
  const Analysis a = analyzed(sampleOf([](double, double, int) { return 0.25; }));
  EXPECT_EQ(a.values.variance, 0.0);
  EXPECT_EQ(a.values.min, 0.25f);
  EXPECT_EQ(a.values.max, 0.25f);
  EXPECT_EQ(a.values.mean, 0.25f);
  EXPECT_EQ(a.values.nearExtremes, 0.0);
  EXPECT_EQ(a.spectrum.totalPower, 0.0);
  EXPECT_FALSE(a.spectrum.peakFrequency.has_value());
  EXPECT_FALSE(a.spectrum.fractionAboveCutoff.has_value());
  EXPECT_FALSE(a.spectrum.anisotropy.has_value());
  EXPECT_FALSE(a.periodX.period.has_value());
  EXPECT_FALSE(a.latticeLines.rows.has_value());
  EXPECT_FALSE(a.seedCorrelation.defined);
}

TEST(AnalyzePeriod, RandomSignalRepeatingEvery61Units) {
  // A smooth random signal of period exactly 61 lattice units.
  White white{61};
  std::vector<double> phase(40);
  for (double& p : phase) p = kTwoPi * white.next();
  const Analysis a = analyzed(sampleOf([&](double x, double, int) {
    double v = 0;
    for (int k = 1; k <= 40; ++k)
      v += std::sin(kTwoPi * k * x / 61 + phase[std::size_t(k - 1)]) / k;
    return v;
  }));
  ASSERT_TRUE(a.periodX.period);
  EXPECT_NEAR(*a.periodX.period, 61.0, kStripScale);
}

TEST(AnalyzeLattice, StepsAtLatticeRowsShowAndSmoothFieldsDoNot) {
  White white{7};
  // A jump at every integer y, on top of white noise.
  const Analysis stepped = analyzed(sampleOf([&](double, double y, int) {
    return 0.1 * white.next() + 0.5 * std::fmod(std::floor(y), 2.0);
  }));
  ASSERT_TRUE(stepped.latticeLines.rows);
  EXPECT_GT(*stepped.latticeLines.rows, 3.0);
  EXPECT_NEAR(*stepped.latticeLines.columns, 1.0, 0.1);
  // A kink at every integer y (the slope jumps from 1 to -1) is a crease.
  const Analysis kinked = analyzed(sampleOf([&](double, double y, int) {
    const double f = y - std::floor(y) - 0.5;
    return f * f + 0.01 * white.next();
  }));
  ASSERT_TRUE(kinked.latticeLines.creaseRows);
  EXPECT_GT(*kinked.latticeLines.creaseRows, 3.0);
  // A sine along x at exactly the lattice frequency is a lattice peak.
  const Analysis peaked = analyzed(
      sampleOf([&](double x, double, int) { return 0.2 * white.next() + std::sin(kTwoPi * x); }));
  ASSERT_FALSE(peaked.spectrum.latticePeaks.empty());
  EXPECT_GT(*peaked.spectrum.latticePeaks[0].ratio, 100.0);
}

TEST(AnalyzeDeterminism, SameInputSameNumbers) {
  const auto make = [] {
    White white{99};
    return sampleOf([&](double x, double, int) { return std::sin(x) + 0.3 * white.next(); }, 3);
  };
  const Analysis a = analyzed(make());
  const Analysis b = analyzed(make());
  EXPECT_EQ(analysisJson(a), analysisJson(b));
  EXPECT_EQ(analysisTable(a), analysisTable(b));
}

TEST(AnalyzeErrors, EmptyOrTinySamplesAreRefused) {
  Sample s;
  EXPECT_FALSE(analyzeSample(s, 1.0).ok());
  s = sampleOf([](double, double, int) { return 0.0; });
  s.slices[1].resize(10);  // a slice of another size
  const auto r = analyzeSample(s, 1.0);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("256x256"), std::string::npos) << r.error().message;
}

}  // namespace
}  // namespace noisegen::analyze
