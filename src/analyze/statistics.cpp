#include "analyze/statistics.h"

#include <algorithm>
#include <cmath>

namespace noisegen::analyze {

ValueStatistics valueStatistics(std::span<const std::span<const float>> samples,
                                const HistogramOptions& options) {
  ValueStatistics out;
  out.histogramRange = options;
  out.histogram.assign(std::size_t(std::max(options.bins, 1)), 0);
  double sum = 0;
  bool first = true;
  for (std::span<const float> sample : samples) {
    for (float v : sample) {
      sum += v;
      out.min = first ? v : std::min<double>(out.min, v);
      out.max = first ? v : std::max<double>(out.max, v);
      first = false;
      ++out.count;
    }
  }
  if (out.count == 0) return out;
  out.mean = sum / double(out.count);
  const double width = (options.high - options.low) / double(out.histogram.size());
  const double tenth = 0.1 * (out.max - out.min);
  double squares = 0;
  std::uint64_t near = 0, outside = 0;
  for (std::span<const float> sample : samples) {
    for (float v : sample) {
      const double d = v - out.mean;
      squares += d * d;
      if (tenth > 0 && (v <= out.min + tenth || v >= out.max - tenth)) ++near;
      if (std::abs(v) > 1.0) ++outside;
      if (v < options.low) {
        ++out.below;
      } else if (v >= options.high) {
        ++out.above;
      } else {
        const auto bin = static_cast<std::size_t>((v - options.low) / width);
        ++out.histogram[std::min(bin, out.histogram.size() - 1)];
      }
    }
  }
  out.variance = squares / double(out.count);
  out.nearExtremes = double(near) / double(out.count);
  out.outsideUnit = double(outside) / double(out.count);
  return out;
}

Correlation pearson(std::span<const float> a, std::span<const float> b) {
  const std::size_t n = std::min(a.size(), b.size());
  if (n == 0) return {};
  double ma = 0, mb = 0;
  for (std::size_t i = 0; i < n; ++i) {
    ma += a[i];
    mb += b[i];
  }
  ma /= double(n);
  mb /= double(n);
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double da = a[i] - ma, db = b[i] - mb;
    sab += da * db;
    saa += da * da;
    sbb += db * db;
  }
  if (!(saa > 0) || !(sbb > 0)) return {};
  return {true, sab / std::sqrt(saa * sbb)};
}

}  // namespace noisegen::analyze
