// noisegen analyze through the Renderer on lavapipe: the same request gives
// the same numbers bit for bit, and the periods it finds are the hashes'
// periods (61, 289, 256, none for pcg) and a --period's.
#include <gtest/gtest.h>

#include "analyze/analysis.h"
#include "analyze/report.h"
#include "gpu/vulkan_fixture.h"

namespace noisegen::analyze {
namespace {

using noisegen::testing::vulkan;

AnalyzeRequest smallRequest(const Variant& variant, int maxPeriod = 128) {
  AnalyzeRequest request;
  request.variant = variant;
  request.sample.width = 128;
  request.sample.height = 128;
  request.sample.slices = 2;
  request.sample.maxPeriod = maxPeriod;
  return request;
}

Variant withHash(Hash hash, int dim = 3) {
  Variant v;
  v.dim = dim;
  v.hash = hash;
  return v;
}

TEST(AnalyzeGpu, SameRequestSameNumbers) {
  const AnalyzeRequest request = smallRequest(withHash(Hash::mod289));
  auto a = analyzeVariant(vulkan(), request);
  auto b = analyzeVariant(vulkan(), request);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(analysisJson(*a), analysisJson(*b));
  EXPECT_EQ(a->firstSlice, b->firstSlice);
}

TEST(AnalyzeGpu, PeriodsAreTheHashPeriods) {
  struct Case {
    Hash hash;
    int dim;
    double period;  // 0: none
  };
  for (const Case& c :
       {Case{Hash::mod61, 3, 61}, Case{Hash::mod61, 1, 61}, Case{Hash::mod289, 2, 289},
        Case{Hash::perm, 3, 256}, Case{Hash::pcg, 3, 0}}) {
    auto a = analyzeVariant(vulkan(), smallRequest(withHash(c.hash, c.dim), 300));
    ASSERT_TRUE(a.ok()) << a.error().message;
    const std::string name = a->variant;
    if (c.period == 0) {
      EXPECT_FALSE(a->periodX.period.has_value()) << name << " " << *a->periodX.period;
      continue;
    }
    ASSERT_TRUE(a->periodX.period.has_value()) << name;
    EXPECT_DOUBLE_EQ(*a->periodX.period, c.period) << name;
    EXPECT_GT(a->periodX.correlation, 0.999) << name;
    if (c.dim >= 2) {
      ASSERT_TRUE(a->periodY && a->periodY->period) << name;
      EXPECT_DOUBLE_EQ(*a->periodY->period, c.period) << name;
    }
  }
}

TEST(AnalyzeGpu, ShapedPeriodIsFound) {
  Variant v = withHash(Hash::pcg, 2);
  v.shaping.fractal = Fractal::fbm;
  v.shaping.period = {7, 7, 0, 0};
  ASSERT_TRUE(validate(v).ok()) << validate(v).error().message;
  auto a = analyzeVariant(vulkan(), smallRequest(v, 32));
  ASSERT_TRUE(a.ok()) << a.error().message;
  ASSERT_TRUE(a->periodX.period.has_value());
  EXPECT_DOUBLE_EQ(*a->periodX.period, 7.0);
}

TEST(AnalyzeGpu, NoiseIsBandLimitedAndCentred) {
  auto a = analyzeVariant(vulkan(), smallRequest(withHash(Hash::pcg)));
  ASSERT_TRUE(a.ok());
  EXPECT_LT(std::abs(a->values.mean), 0.05);
  EXPECT_GT(a->values.variance, 0.01);
  // Gradient noise keeps most of its energy below the lattice frequency.
  EXPECT_LT(*a->spectrum.fractionAboveCutoff, 0.1);
  EXPECT_GT(*a->spectrum.peakFrequency, 0.1);
  EXPECT_LT(*a->spectrum.peakFrequency, 1.0);
}

}  // namespace
}  // namespace noisegen::analyze
