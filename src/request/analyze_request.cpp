#include "request/analyze_request.h"

#include <cmath>

#include "io/image_writer.h"
#include "io/output_paths.h"
#include "request/lookup_request.h"
#include "request/numbers.h"
#include "run/limits.h"
#include "variant/registry.h"

namespace noisegen {
namespace {

// The fields a hash mode reads; every other given field does nothing there.
bool readByHashMode(std::string_view name, AnalyzeMode mode) {
  if (name == "dim" || name == "seed") return true;
  if (mode == AnalyzeMode::hashes) return name == "hashes" || name == "json";
  return name == "hash-stream" || name == "words" || name == "output";
}

Status checkModeFields(const Fields& fields, AnalyzeMode mode) {
  if (mode == AnalyzeMode::variant) {
    for (std::string_view name : {"words", "output"}) {
      if (fields.given(name)) {
        return usageError(field(name) + ": only with " + field("hash-stream") +
                          " (the report goes to " + field("json") + " and " + field("png") + ")");
      }
    }
    return okStatus();
  }
  const std::string modeName = field(mode == AnalyzeMode::hashes ? "hashes" : "hash-stream");
  for (const std::string& name : fields.givenNames()) {
    if (!readByHashMode(name, mode)) {
      return usageError(field(name) + ": does nothing with " + modeName +
                        (mode == AnalyzeMode::hashes ? ", which measures every hash of the registry"
                                                     : ", which writes a hash's raw stream"));
    }
  }
  return okStatus();
}

Result<analyze::SampleOptions> sampleFromFields(const Fields& fields) {
  analyze::SampleOptions s;
  auto size = parseSize(fields.text("size"), "size", kMaxAnalyzeSide);
  if (!size) return size.error();
  if (size->x < kMinAnalyzeSide || size->y < kMinAnalyzeSide) {
    return usageError(field("size") + " " + fields.text("size") + ": each side must be " +
                      std::to_string(kMinAnalyzeSide) + " to " + std::to_string(kMaxAnalyzeSide));
  }
  auto slices = parseInteger(fields.text("slices"), "slices", 1, kMaxAnalyzeSlices);
  if (!slices) return slices.error();
  if (*slices * size->x * size->y > kMaxAnalyzeSamples) {
    return usageError(field("slices") + " " + std::to_string(*slices) +
                      ": slices x width x height must be at most " +
                      std::to_string(kMaxAnalyzeSamples));
  }
  auto period =
      parseInteger(fields.text("max-period"), "max-period", kMinAnalyzePeriod, kMaxAnalyzePeriod);
  if (!period) return period.error();
  auto scale = parseNumber(fields.text("scale"), "scale");
  if (!scale) return scale.error();
  if (!(*scale > 0.0 && *scale <= 1.0)) {
    return usageError(field("scale") + " " + fields.text("scale") +
                      ": must be greater than 0 and at most 1");
  }
  auto origin = parseVector(fields.text("origin"), "origin");
  if (!origin) return origin.error();
  for (int axis = 0; axis < 4; ++axis) {
    if (std::abs((*origin)[axis]) > 1e6) {
      return usageError(field("origin") + " " + quoteToken(fields.text("origin")) +
                        ": each component must be within +-1e6");
    }
  }
  s.width = size->x;
  s.height = size->y;
  s.slices = static_cast<int>(*slices);
  s.scale = *scale;
  s.origin = *origin;
  s.maxPeriod = static_cast<int>(*period);
  return s;
}

Status readVariantMode(const Fields& fields, AnalyzeRunRequest& request) {
  auto chosen = variantAndLookupsFromFields(fields);
  if (!chosen) return chosen.error();
  auto sample = sampleFromFields(fields);
  if (!sample) return sample.error();
  auto cutoff = parseNumber(fields.text("cutoff"), "cutoff");
  if (!cutoff) return cutoff.error();
  const double nyquist = 0.5 / sample->scale;
  if (!(*cutoff > 0.0 && *cutoff <= nyquist)) {
    return usageError(field("cutoff") + " " + fields.text("cutoff") +
                      ": must be greater than 0 and at most " + messageNumber(nyquist) +
                      " (the Nyquist frequency, 0.5 / " + field("scale") + ")");
  }
  auto bins = parseInteger(fields.text("bins"), "bins", kMinHistogramBins, kMaxHistogramBins);
  if (!bins) return bins.error();
  request.analysis.variant = chosen->variant;
  request.analysis.split = chosen->split;
  request.analysis.sample = *sample;
  request.analysis.cutoff = *cutoff;
  request.analysis.histogram.bins = static_cast<int>(*bins);
  request.png = fields.text("png");
  if (!request.png.empty()) {
    if (io::formatFromPath(request.png) != io::ImageFormat::png) {
      return usageError(field("png") + " " + quoteToken(request.png) +
                        ": the report is a .png file");
    }
    NG_TRY(io::checkOutputPath(request.png, "png"));
  }
  return okStatus();
}

Status readHashStream(const Fields& fields, AnalyzeRunRequest& request) {
  auto hash = findNamed(hashes(), fields.text("hash-stream"), "hash-stream", "hash");
  if (!hash) return hash.error();
  request.hash = (*hash)->value;
  request.output = fields.text("output");
  if (request.output.empty()) {
    return usageError(field("hash-stream") + ": needs " + field("output") +
                      " FILE (or - for stdout)");
  }
  const bool toStdout = request.output == "-";
  auto words = parseInteger(fields.text("words"), "words", toStdout ? 0 : 1, kMaxHashStreamWords);
  if (!words) return words.error();
  request.words = *words;
  return io::checkOutputPath(request.output, "output");
}

}  // namespace

Result<AnalyzeRunRequest> analyzeRequestFromFields(const Fields& fields) {
  AnalyzeRunRequest request;
  if (fields.given("hashes") && fields.given("hash-stream")) {
    return usageError(field("hashes") + " and " + field("hash-stream") + ": give one of them");
  }
  request.mode = fields.given("hashes")        ? AnalyzeMode::hashes
                 : fields.given("hash-stream") ? AnalyzeMode::hashStream
                                               : AnalyzeMode::variant;
  NG_TRY(checkModeFields(fields, request.mode));
  request.json = fields.text("json");
  if (!request.json.empty()) NG_TRY(io::checkOutputPath(request.json, "json"));
  if (request.mode == AnalyzeMode::variant) {
    request.device = fields.text("device");
    NG_TRY(readVariantMode(fields, request));
    return request;
  }
  auto dim = parseInteger(fields.text("dim"), "dim", kMinDim, kMaxDim);
  if (!dim) return dim.error();
  request.dim = static_cast<int>(*dim);
  auto seed = parseInteger(fields.text("seed"), "seed", 0, 4294967295);
  if (!seed) return seed.error();
  request.seed = static_cast<std::uint32_t>(*seed);
  if (request.mode == AnalyzeMode::hashStream) NG_TRY(readHashStream(fields, request));
  return request;
}

}  // namespace noisegen
