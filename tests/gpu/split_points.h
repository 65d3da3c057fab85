// What the split tests share: a parsed variant, random lattice points, the
// values an evaluator gives there on lavapipe, and the largest difference
// of two such lists.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "gpu/vulkan_fixture.h"
#include "ref/reference.h"
#include "run/evaluator.h"
#include "run/lookup_textures.h"
#include "variant/variant.h"

namespace noisegen::testing {

inline Variant parsed(const char* name) {
  auto variant = parseVariant(name);
  EXPECT_TRUE(variant.ok()) << name << ": " << (variant.ok() ? "" : variant.error().message);
  return variant.ok() ? *variant : Variant{};
}

// `count` points with cells in [-range, range] and fractions in [0, 1)
// that float holds exactly.
inline std::vector<ref::LatticePoint> randomPoints(int dim, int count, int range,
                                                   std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> cell(-range, range);
  std::uniform_real_distribution<float> frac(0.0f, 1.0f);
  std::vector<ref::LatticePoint> points(static_cast<std::size_t>(count));
  for (auto& point : points) {
    for (int axis = 0; axis < dim; ++axis) {
      point.cell[axis] = cell(rng);
      point.frac[axis] = double(std::min(frac(rng), std::nextafter(1.0f, 0.0f)));
    }
  }
  return points;
}

inline std::vector<float> evaluate(const Variant& variant, const SplitOptions& options,
                                   const std::vector<ref::LatticePoint>& points) {
  auto evaluator = Evaluator::create(vulkan(), variant, ShaderForm::evaluator, options);
  EXPECT_TRUE(evaluator.ok()) << canonicalName(variant) << ": " << evaluator.error().message;
  if (!evaluator) return {};
  auto values = evaluator->evaluate(points);
  EXPECT_TRUE(values.ok()) << values.error().message;
  return values.ok() ? *values : std::vector<float>{};
}

// 1e9 when the lists differ in length or are empty (a failed evaluation).
inline double maxDifference(const std::vector<float>& a, const std::vector<float>& b) {
  double worst = 0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    worst = std::max(worst, std::abs(double(a[i]) - double(b[i])));
  }
  return a.size() == b.size() && !a.empty() ? worst : 1e9;
}

}  // namespace noisegen::testing
