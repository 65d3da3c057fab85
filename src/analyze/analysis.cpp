#include "analyze/analysis.h"

namespace noisegen::analyze {
namespace {

std::vector<Field> fieldsOf(const Sample& sample) {
  std::vector<Field> fields;
  for (std::size_t k = 0; k < sample.slices.size(); ++k) {
    Field f;
    f.width = sample.width;
    f.height = sample.height;
    f.values = sample.slices[k];
    f.scale = sample.scale;
    f.originX = k < sample.origins.size() ? sample.origins[k].x : 0.0;
    f.originY = k < sample.origins.size() ? sample.origins[k].y : 0.0;
    f.rowsOnly = sample.rowsOnly;
    fields.push_back(f);
  }
  return fields;
}

// The slices of both seeds, one after the other, as one sequence each.
Correlation seedCorrelation(const Sample& sample) {
  std::vector<float> a, b;
  for (const auto& slice : sample.slices) a.insert(a.end(), slice.begin(), slice.end());
  for (const auto& slice : sample.seedSlices) b.insert(b.end(), slice.begin(), slice.end());
  if (a.size() != b.size()) return {};
  return pearson(a, b);
}

}  // namespace

Result<Analysis> analyzeSample(const Sample& sample, double cutoff,
                               const HistogramOptions& histogram) {
  if (sample.slices.empty() || sample.width < 4 || (!sample.rowsOnly && sample.height < 4)) {
    return usageError("analyze: the sample needs at least one slice of 4x4 values");
  }
  Analysis out;
  out.sample.width = sample.width;
  out.sample.height = sample.height;
  out.sample.slices = static_cast<int>(sample.slices.size());
  out.sample.scale = sample.scale;
  const std::vector<Field> fields = fieldsOf(sample);
  PowerSpectrum power(sample.width, sample.height, sample.scale, sample.rowsOnly);
  for (const Field& field : fields) NG_TRY(power.add(field));
  out.spectrum = summarize(power, cutoff);
  out.power = std::move(power);
  std::vector<std::span<const float>> spans(sample.slices.begin(), sample.slices.end());
  out.values = valueStatistics(spans, histogram);
  out.latticeLines = latticeLines(fields);
  out.periodX = findPeriod(sample.stripsX, sample.stripScale);
  if (!sample.stripsY.empty()) out.periodY = findPeriod(sample.stripsY, sample.stripScale);
  out.otherSeed = sample.otherSeed;
  out.seedCorrelation = seedCorrelation(sample);
  out.firstSlice = sample.slices.front();
  return out;
}

Result<Analysis> analyzeVariant(const vk::Context& context, const AnalyzeRequest& request) {
  auto sample = renderSample(context, request.variant, request.sample, request.split);
  if (!sample) return sample.error();
  auto out = analyzeSample(*sample, request.cutoff, request.histogram);
  if (!out) return out.error();
  out->variant = canonicalName(request.variant);
  out->device = context.info().name;
  out->sample = request.sample;
  out->dim = request.variant.dim;
  return out;
}

}  // namespace noisegen::analyze
