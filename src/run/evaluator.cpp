#include "run/evaluator.h"

#include <algorithm>
#include <cstring>
#include <vector>

#include "gen/generate.h"
#include "run/descriptors.h"
#include "run/tables.h"

namespace noisegen {
namespace {

// std430 layout of NgPoint in templates/main/eval.comp.
struct GpuPoint {
  std::int32_t cell[4];
  float frac[4];
};
static_assert(sizeof(GpuPoint) == 32);

}  // namespace

Result<Evaluator> Evaluator::create(const vk::Context& context, const Variant& variant,
                                    ShaderForm form, const SplitOptions& split) {
  auto glsl = generateGlsl(variant, glslOptionsFor(form, split));
  if (!glsl) return glsl.error();
  auto spirv = compileCompute(glsl->source, glsl->name);
  if (!spirv) return spirv.error();
  std::unique_ptr<LookupTextures> lookups;
  if (variant.split != Split::compute) {
    auto baked = LookupTextures::create(context, variant, split);
    if (!baked) return baked.error();
    lookups = std::move(*baked);
  }
  const std::vector<VkDescriptorType> bindings =
      descriptorTypes(form, lookups ? lookups->count() : 0);
  auto kernel = vk::ComputeKernel::create(context, *spirv, bindings, sizeof(std::uint32_t));
  if (!kernel) return kernel.error();
  auto dispatcher = vk::Dispatcher::create(context);
  if (!dispatcher) return dispatcher.error();
  auto points = vk::Buffer::create(context, kBatch * sizeof(GpuPoint), "eval points buffer");
  if (!points) return points.error();
  const int channels =
      form == ShaderForm::evaluator ? outputChannels(variant.shaping, variant.dim) : 1;
  auto values = vk::Buffer::create(
      context, kBatch * sizeof(float) * static_cast<std::size_t>(channels), "eval values buffer");
  if (!values) return values.error();
  auto tables = createTablesBuffer(context, variant);
  if (!tables) return tables.error();

  Evaluator out;
  out.dim_ = variant.dim;
  out.channels_ = channels;
  out.kernel_ = std::make_unique<vk::ComputeKernel>(std::move(*kernel));
  out.dispatcher_ = std::make_unique<vk::Dispatcher>(std::move(*dispatcher));
  out.points_ = std::make_unique<vk::Buffer>(std::move(*points));
  out.values_ = std::make_unique<vk::Buffer>(std::move(*values));
  out.tables_ = std::make_unique<vk::Buffer>(std::move(*tables));
  out.kernel_->bindBuffer(0, *out.points_);
  out.kernel_->bindBuffer(1, *out.values_);
  out.kernel_->bindBuffer(static_cast<std::uint32_t>(tablesBinding(form)), *out.tables_);
  if (lookups) {
    GlslOptions glslOptions;
    glslOptions.form = form;
    lookups->bind(*out.kernel_, static_cast<std::uint32_t>(lookupBinding(glslOptions)));
    out.lookups_ = std::move(lookups);
  }
  return out;
}

Result<std::vector<float>> Evaluator::evaluate(std::span<const ref::LatticePoint> points) {
  auto words = evaluateWords(points);
  if (!words) return words.error();
  std::vector<float> out(words->size());
  std::memcpy(out.data(), words->data(), words->size() * sizeof(float));
  return out;
}

Result<std::vector<std::uint32_t>> Evaluator::evaluateWords(
    std::span<const ref::LatticePoint> points) {
  std::vector<std::uint32_t> out;
  const auto channels = static_cast<std::size_t>(channels_);
  out.reserve(points.size() * channels);
  for (std::size_t start = 0; start < points.size(); start += kBatch) {
    const std::size_t count = std::min(kBatch, points.size() - start);
    auto* gpu = static_cast<GpuPoint*>(points_->data());
    for (std::size_t i = 0; i < count; ++i) {
      const ref::LatticePoint& point = points[start + i];
      // Components past the dimension do not exist for the variant: zero them,
      // since the nested hashes read all four.
      for (int axis = 0; axis < 4; ++axis) {
        const bool used = axis < dim_;
        gpu[i].cell[axis] = used ? point.cell[axis] : 0;
        gpu[i].frac[axis] = used ? static_cast<float>(point.frac[axis]) : 0.0f;
      }
    }
    NG_TRY(points_->flush());
    const auto count32 = static_cast<std::uint32_t>(count);
    std::byte push[sizeof count32];
    std::memcpy(push, &count32, sizeof count32);
    const auto groups = static_cast<std::uint32_t>((count + kEvalLocalSize - 1) / kEvalLocalSize);
    auto timing = dispatcher_->run(*kernel_, groups, 1, push);
    if (!timing) return timing.error();
    NG_TRY(values_->invalidate());
    const auto* values = static_cast<const std::uint32_t*>(values_->data());
    out.insert(out.end(), values, values + count * channels);
  }
  return out;
}

}  // namespace noisegen
