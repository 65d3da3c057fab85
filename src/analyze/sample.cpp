#include "analyze/sample.h"

#include <cmath>

#include "run/renderer.h"

namespace noisegen::analyze {
namespace {

// The first channel (the value; R for a pattern) of `height` rows of `params`.
Result<std::vector<float>> renderValues(Renderer& renderer, const PlaneParams& params, int height) {
  const int channels = renderer.channels();
  std::vector<float> out;
  out.reserve(std::size_t(params.width) * std::size_t(height));
  NG_TRY(renderer.render(params, height, [&](int, int, std::span<const float> values) -> Status {
    for (std::size_t i = 0; i < values.size(); i += std::size_t(channels)) out.push_back(values[i]);
    return okStatus();
  }));
  return out;
}

PlaneParams sliceParams(const SampleOptions& options, const glm::dvec4& origin, int dim) {
  Plane plane;
  plane.width = options.width;
  plane.height = options.height;
  plane.origin = origin;
  plane.scale = options.scale;
  PlaneParams params = planeParams(plane, dim);
  if (dim == 1) params.stepY.x = static_cast<float>(rowAdvance1d(options.width, options.scale));
  return params;
}

// kStrips lines of 2 * maxPeriod lattice units along `axis` (0: x, 1: y).
PlaneParams stripParams(const SampleOptions& options, int axis, int dim) {
  Plane plane;
  plane.width = 2 * options.maxPeriod * static_cast<int>(1.0 / kStripScale);
  plane.height = kStrips;
  plane.origin = options.origin;
  plane.origin.y += 0.3;
  plane.origin.x += 0.3 * axis;
  plane.scale = kStripScale;
  PlaneParams params = planeParams(plane, dim);
  const float across = dim == 1 ? float(2 * options.maxPeriod) : 1.375f;
  params.stepX = glm::vec4(0.0f);
  params.stepY = glm::vec4(0.0f);
  params.stepX[axis] = static_cast<float>(kStripScale);
  params.stepY[dim == 1 ? 0 : 1 - axis] = across;
  return params;
}

Result<std::vector<std::vector<float>>> renderStrips(Renderer& renderer,
                                                     const SampleOptions& options, int axis) {
  const PlaneParams params = stripParams(options, axis, renderer.variant().dim);
  auto values = renderValues(renderer, params, kStrips);
  if (!values) return values.error();
  std::vector<std::vector<float>> strips;
  const auto length = std::ptrdiff_t(params.width);
  for (int k = 0; k < kStrips; ++k) {
    const auto begin = values->begin() + k * length;
    strips.emplace_back(begin, begin + length);
  }
  return strips;
}

}  // namespace

double rowAdvance1d(int width, double scale) { return std::ceil(width * scale); }

Result<Sample> renderSample(const vk::Context& context, const Variant& variant,
                            const SampleOptions& options, const SplitOptions& split) {
  auto renderer = Renderer::create(context, variant, {}, split);
  if (!renderer) return renderer.error();
  Variant other = variant;
  other.seed = variant.seed + 1;  // wraps at 2^32
  auto otherRenderer = Renderer::create(context, other, {}, split);
  if (!otherRenderer) return otherRenderer.error();

  Sample sample;
  sample.width = options.width;
  sample.height = options.height;
  sample.scale = options.scale;
  sample.rowsOnly = variant.dim == 1;
  sample.otherSeed = other.seed;
  for (int k = 0; k < options.slices; ++k) {
    const glm::dvec4 origin = options.origin + double(k) * kSliceStep;
    const PlaneParams params = sliceParams(options, origin, variant.dim);
    auto values = renderValues(*renderer, params, options.height);
    if (!values) return values.error();
    auto seeded = renderValues(*otherRenderer, params, options.height);
    if (!seeded) return seeded.error();
    sample.origins.push_back(origin);
    sample.slices.push_back(std::move(*values));
    sample.seedSlices.push_back(std::move(*seeded));
  }
  auto stripsX = renderStrips(*renderer, options, 0);
  if (!stripsX) return stripsX.error();
  sample.stripsX = std::move(*stripsX);
  if (variant.dim >= 2) {
    auto stripsY = renderStrips(*renderer, options, 1);
    if (!stripsY) return stripsY.error();
    sample.stripsY = std::move(*stripsY);
  }
  return sample;
}

}  // namespace noisegen::analyze
