// noisegen analyze: request -> result. Renders a sample of a variant on the
// device (analyze/sample.h) and measures it: spectrum, anisotropy, value
// statistics, lattice artifacts, repetition and the correlation between
// seeds. Every step is deterministic: the same request gives the same
// numbers, bit for bit. Definitions: docs/quality.md.
#pragma once

#include <string>
#include <vector>

#include "analyze/lattice_lines.h"
#include "analyze/repetition.h"
#include "analyze/sample.h"
#include "analyze/spectrum.h"
#include "analyze/statistics.h"
#include "util/result.h"
#include "variant/variant.h"
#include "vk/context.h"

namespace noisegen::analyze {

struct AnalyzeRequest {
  Variant variant;
  SampleOptions sample;
  SplitOptions split;
  double cutoff = 1.0;  // cycles per lattice unit, for the energy above it
  HistogramOptions histogram;
};

struct Analysis {
  std::string variant;  // canonical name
  std::string device;
  SampleOptions sample;
  int dim = 3;
  SpectrumSummary spectrum;
  PowerSpectrum power{1, 1, 1.0, false};  // the averaged spectrum, for the report image
  ValueStatistics values;
  LatticeLines latticeLines;
  PeriodEstimate periodX;
  std::optional<PeriodEstimate> periodY;  // dims 2-4
  std::uint32_t otherSeed = 1;
  Correlation seedCorrelation;    // between the slices at the seed and at otherSeed
  std::vector<float> firstSlice;  // sample.width x sample.height, for the report image
};

// Measures a sample that is already rendered (or synthetic).
Result<Analysis> analyzeSample(const Sample& sample, double cutoff,
                               const HistogramOptions& histogram = {});

// Renders the request's sample on `context` and measures it.
Result<Analysis> analyzeVariant(const vk::Context& context, const AnalyzeRequest& request);

}  // namespace noisegen::analyze
