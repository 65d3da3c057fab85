#include "analyze/repetition.h"

#include <algorithm>

#include "analyze/fft.h"

namespace noisegen::analyze {

PeriodEstimate findPeriod(std::span<const std::vector<float>> strips, double scale) {
  PeriodEstimate out;
  if (strips.empty() || strips.front().size() < 4) return out;
  const std::size_t n = strips.front().size();
  const std::size_t maxLag = n / 2;  // at least half of the strip overlaps itself
  out.maxLag = double(maxLag) * scale;
  std::vector<double> mean(maxLag + 1, 0.0);
  int used = 0;
  for (const std::vector<float>& strip : strips) {
    if (strip.size() != n) continue;
    double m = 0;
    for (float v : strip) m += v;
    m /= double(n);
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) x[i] = strip[i] - m;
    const std::vector<double> r = autocorrelation(x);
    if (!(r[0] > 0)) continue;  // a constant strip says nothing about a period
    // Normalized by the overlap, so a lag is not penalized for its length.
    for (std::size_t lag = 0; lag <= maxLag; ++lag)
      mean[lag] += (r[lag] / double(n - lag)) / (r[0] / double(n));
    ++used;
  }
  if (used == 0) return out;
  for (double& v : mean) v /= used;
  std::size_t lag = 1;
  while (lag <= maxLag && mean[lag] >= kDecorrelated) ++lag;
  for (; lag <= maxLag; ++lag) {
    out.correlation = std::max(out.correlation, mean[lag]);
    if (mean[lag] < kPeriodCorrelation) continue;
    while (lag < maxLag && mean[lag + 1] > mean[lag]) ++lag;  // climb to the local maximum
    out.period = double(lag) * scale;
    out.correlation = mean[lag];
    break;
  }
  return out;
}

}  // namespace noisegen::analyze
