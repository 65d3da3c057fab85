// Value statistics of sampled noise: moments, range, histogram, and how much
// of the range the noise uses. Definitions: docs/quality.md.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace noisegen::analyze {

struct HistogramOptions {
  int bins = 60;
  double low = -1.5;  // the histogram covers [low, high); values outside are counted apart
  double high = 1.5;
};

struct ValueStatistics {
  std::uint64_t count = 0;
  double mean = 0;
  double variance = 0;  // population variance
  double min = 0;
  double max = 0;
  // Samples in the outer tenth of [min, max] at either end: how often the
  // noise comes near its extremes (0 for a constant).
  double nearExtremes = 0;
  double outsideUnit = 0;  // |v| > 1: clipped by an 8-bit [-1, 1] mapping
  HistogramOptions histogramRange;
  std::vector<std::uint64_t> histogram;
  std::uint64_t below = 0;  // v < low
  std::uint64_t above = 0;  // v >= high
};

// Over every value of every sample; exact two-pass sums in double.
ValueStatistics valueStatistics(std::span<const std::span<const float>> samples,
                                const HistogramOptions& options = {});

// Pearson correlation of two equally long sequences (no value when either
// is constant).
struct Correlation {
  bool defined = false;
  double value = 0;
};
Correlation pearson(std::span<const float> a, std::span<const float> b);

}  // namespace noisegen::analyze
