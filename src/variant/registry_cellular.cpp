// Cellular noise's feature and metric rows (variant/registry.h).
#include <algorithm>
#include <array>
#include <cstdint>

#include "variant/registry.h"

namespace noisegen {
namespace {

constexpr std::array kFeatures{
    FeatureInfo{Feature::f1, "f1", "F1: distance to the nearest feature point", false},
    FeatureInfo{Feature::f2, "f2", "F2: distance to the second-nearest feature point", true},
    FeatureInfo{Feature::f2f1, "f2f1", "F2 - F1: 0 on the borders between cells", true},
    FeatureInfo{Feature::cell, "cell",
                "the nearest point's cell value in [-1, 1] (a Voronoi mosaic)", false},
};

constexpr std::array kMetrics{
    MetricInfo{Metric::euclidean, "euclidean", "sqrt(sum d_i^2): round cells"},
    MetricInfo{Metric::squared, "squared", "sum d_i^2: the squared euclidean distance"},
    MetricInfo{Metric::manhattan, "manhattan", "sum |d_i|: diamond-shaped cells"},
    MetricInfo{Metric::chebyshev, "chebyshev", "max |d_i|: square cells"},
};

template <typename Table, typename Value>
const auto& lookup(const Table& table, Value value) {
  return *std::find_if(table.begin(), table.end(),
                       [&](const auto& entry) { return entry.value == value; });
}

}  // namespace

bool cellularTakes(const HashInfo& hash) {
  return hash.wordCount >= 4 || hash.range < (std::uint64_t{1} << 32);
}

std::span<const FeatureInfo> features() { return kFeatures; }
std::span<const MetricInfo> metrics() { return kMetrics; }
const FeatureInfo& info(Feature feature) { return lookup(kFeatures, feature); }
const MetricInfo& info(Metric metric) { return lookup(kMetrics, metric); }

}  // namespace noisegen
