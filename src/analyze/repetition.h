// Repetition: the period a noise repeats with, found by autocorrelation of
// long strips of samples. Definition: docs/quality.md.
#pragma once

#include <optional>
#include <span>
#include <vector>

namespace noisegen::analyze {

struct PeriodEstimate {
  // The smallest lag at which the strips correlate with themselves at
  // >= kPeriodCorrelation, after the correlation first fell below
  // kDecorrelated, in lattice units (the local maximum there); none when no
  // lag up to maxLag does.
  std::optional<double> period;
  double correlation = 0;  // the autocorrelation at that lag (or the largest found)
  double maxLag = 0;       // lattice units searched
};

inline constexpr double kPeriodCorrelation = 0.9;
inline constexpr double kDecorrelated = 0.5;

// Each strip is one line of samples `scale` lattice units apart; the strips'
// normalized autocorrelations are averaged, lag by lag, up to half a strip.
PeriodEstimate findPeriod(std::span<const std::vector<float>> strips, double scale);

}  // namespace noisegen::analyze
