#include "run/renderer.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <vector>

#include "gen/assembly.h"
#include "gen/generate.h"
#include "gen/specialization.h"
#include "run/descriptors.h"
#include "run/tables.h"

namespace noisegen {
namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

std::uint32_t groupsFor(std::uint32_t items, int localSize) {
  return (items + static_cast<std::uint32_t>(localSize) - 1) /
         static_cast<std::uint32_t>(localSize);
}

}  // namespace

int rowStride(int width) {
  return (width + kColumnsPerInvocation - 1) / kColumnsPerInvocation * kColumnsPerInvocation;
}

int bandRows(int width, int height, int channels) {
  const std::size_t rows =
      Renderer::kMaxBandValues / (static_cast<std::size_t>(std::max(rowStride(width), 1)) *
                                  static_cast<std::size_t>(std::max(channels, 1)));
  return static_cast<int>(std::clamp<std::size_t>(rows, 1, static_cast<std::size_t>(height)));
}

Result<Renderer> Renderer::create(const vk::Context& context, const Variant& variant,
                                  const CompileOptions& options, const SplitOptions& split,
                                  std::unique_ptr<LookupTextures> lookups, RenderForm form) {
  const RenderForm resolved = resolveRenderForm(form, context.info());
  auto start = Clock::now();
  GlslOptions glslOptions = glslOptionsFor(shaderFormOf(resolved), split);
  glslOptions.wideStores = context.shaderInt64();
  auto glsl = generateGlsl(variant, glslOptions);
  if (!glsl) return glsl.error();
  const double generateMs = millisecondsSince(start);

  start = Clock::now();
  auto spirv = compileCompute(glsl->source, glsl->name, options);
  if (!spirv) return spirv.error();
  const double compileMs = millisecondsSince(start);

  double bakeMs = 0;
  if (!lookups && variant.split != Split::compute) {
    auto baked = LookupTextures::create(context, variant, split);
    if (!baked) return baked.error();
    bakeMs = (*baked)->bakeMs();
    lookups = std::move(*baked);
  }
  // A shader with specialization constants gets its pipelines per plane, on
  // first use (pipelineFor): none is built with values no plane may want.
  const bool specialized = !specializationConstants(variant, shaderFormOf(resolved)).empty();
  auto out = assemble(context, *spirv, variant, std::move(lookups), !specialized);
  if (!out) return out.error();
  if (specialized) out->spirv_ = *spirv;
  out->timings_.bakeMs = bakeMs;
  out->form_ = resolved;
  out->columnsPerInvocation_ = columnsPerInvocation(variant, resolved);
  out->paddedRows_ = padsRows(variant, resolved);
  out->spec_ = variant;
  out->timings_.generateMs = generateMs;
  out->timings_.compileMs = compileMs;
  return out;
}

Result<Renderer> Renderer::createFromSpirv(const vk::Context& context, const SpirvModule& spirv,
                                           const Variant& variant,
                                           std::unique_ptr<LookupTextures> lookups) {
  return assemble(context, spirv, variant, std::move(lookups), true);
}

Result<Renderer> Renderer::assemble(const vk::Context& context, const SpirvModule& spirv,
                                    const Variant& variant, std::unique_ptr<LookupTextures> lookups,
                                    bool buildKernel) {
  Renderer out;
  out.context_ = &context;
  out.spec_ = variant;
  out.channels_ = outputChannels(variant.shaping, variant.dim);
  // Shaped variants compute one pixel per invocation (render_shaped.comp) or
  // runs (render_shaped_runs.comp).
  out.columnsPerInvocation_ = columnsPerInvocation(variant, RenderForm::runs);
  out.paddedRows_ = padsRows(variant, RenderForm::runs);
  const auto start = Clock::now();
  auto tables = createTablesBuffer(context, variant);
  if (!tables) return tables.error();
  out.tables_ = std::make_unique<vk::Buffer>(std::move(*tables));
  out.lookups_ = std::move(lookups);
  if (buildKernel) {
    auto kernel = out.makeKernel(spirv, {});
    if (!kernel) return kernel.error();
    out.kernel_ = std::move(*kernel);
  }
  auto dispatcher = vk::Dispatcher::create(context);
  if (!dispatcher) return dispatcher.error();
  out.dispatcher_ = std::make_unique<vk::Dispatcher>(std::move(*dispatcher));
  out.timings_.pipelineMs = millisecondsSince(start);
  return out;
}

// The tables, the lookup textures and (once it exists) the output buffer.
void Renderer::bindResources(vk::ComputeKernel& kernel) const {
  kernel.bindBuffer(static_cast<std::uint32_t>(tablesBinding(ShaderForm::shader)), *tables_);
  if (lookups_) lookups_->bind(kernel, static_cast<std::uint32_t>(lookupBinding(GlslOptions{})));
  if (buffer_) kernel.bindBuffer(0, *buffer_);
}

Status Renderer::ensureBuffer(std::size_t values) {
  const VkDeviceSize bytes = values * sizeof(float);
  if (buffer_ && buffer_->size() >= bytes) return okStatus();
  buffer_.reset();
  auto buffer = vk::Buffer::create(*context_, bytes, "render output buffer");
  if (!buffer) return buffer.error();
  buffer_ = std::make_unique<vk::Buffer>(std::move(*buffer));
  if (kernel_) kernel_->bindBuffer(0, *buffer_);
  for (const Specialized& s : specialized_) s.kernel->bindBuffer(0, *buffer_);
  return okStatus();
}

Result<Renderer::Pipeline> Renderer::pipelineFor(const PlaneParams& params) {
  if (!spirv_) return Pipeline{kernel_.get(), columnsPerInvocation_};
  const std::vector<std::uint32_t> values =
      specializationFor(spec_, ShaderForm::shader, std::span<const float, 4>(&params.stepX[0], 4));
  for (const Specialized& s : specialized_) {
    if (s.values == values) return Pipeline{s.kernel.get(), s.columnsPerInvocation};
  }
  const auto start = Clock::now();
  auto kernel = makeKernel(*spirv_, values);
  if (!kernel) return kernel.error();
  timings_.pipelineMs += millisecondsSince(start);
  const int columns =
      columnsPerInvocationFor(spec_, ShaderForm::shader, values, columnsPerInvocation_);
  specialized_.push_back(Specialized{values, std::move(*kernel), columns});
  return Pipeline{specialized_.back().kernel.get(), columns};
}

Result<std::unique_ptr<vk::ComputeKernel>> Renderer::makeKernel(
    const SpirvModule& spirv, std::span<const std::uint32_t> specialization) const {
  const std::vector<VkDescriptorType> bindings =
      descriptorTypes(ShaderForm::shader, lookups_ ? lookups_->count() : 0);
  auto kernel =
      vk::ComputeKernel::create(*context_, spirv, bindings, sizeof(PlaneParams), 0, specialization);
  if (!kernel) return kernel.error();
  auto made = std::make_unique<vk::ComputeKernel>(std::move(*kernel));
  bindResources(*made);
  return made;
}

Status Renderer::render(const Plane& plane, const BandSink& sink) {
  return render(planeParams(plane, spec_.dim), plane.height, sink);
}

Status Renderer::render(const PlaneParams& plane, int height, const BandSink& sink) {
  const int widthPixels = static_cast<int>(plane.width);
  const int rowsPerBand = bandRows(widthPixels, height, channels_);
  // Values of one row as the sink sees them, and as the shader lays them out
  // (plain noise pads rows to whole runs; shaped variants do not).
  const std::size_t rowValues =
      static_cast<std::size_t>(plane.width) * static_cast<std::size_t>(channels_);
  const std::size_t stride = paddedRows_ ? static_cast<std::size_t>(rowStride(widthPixels)) *
                                               static_cast<std::size_t>(channels_)
                                         : rowValues;
  NG_TRY(ensureBuffer(static_cast<std::size_t>(rowsPerBand) * stride));
  auto pipeline = pipelineFor(plane);
  if (!pipeline) return pipeline.error();
  PlaneParams params = plane;
  for (int y = 0; y < height; y += rowsPerBand) {
    const int rows = std::min(rowsPerBand, height - y);
    params.rows = static_cast<std::uint32_t>(rows);
    params.firstRow = plane.firstRow + static_cast<std::uint32_t>(y);
    std::byte push[sizeof(PlaneParams)];
    std::memcpy(push, &params, sizeof params);
    const auto start = Clock::now();
    auto timing = dispatcher_->run(
        *pipeline->kernel, groupsFor(params.width, kLocalSizeX * pipeline->columnsPerInvocation),
        groupsFor(params.rows, kLocalSizeY), push);
    if (!timing) return timing.error();
    timings_.dispatchWallMs += millisecondsSince(start);
    timings_.gpuMs += timing->gpuNs * 1e-6;
    NG_TRY(buffer_->invalidate());
    const auto* values = static_cast<const float*>(buffer_->data());
    const std::size_t count = static_cast<std::size_t>(rows) * rowValues;
    if (stride == rowValues) {
      NG_TRY(sink(y, rows, std::span<const float>(values, count)));
      continue;
    }
    // Drop the padding at the end of each row (render.comp and
    // render_shaped_runs.comp pad rows to whole runs of kColumnsPerInvocation
    // pixels).
    packed_.resize(count);
    for (std::size_t row = 0; row < static_cast<std::size_t>(rows); ++row) {
      std::memcpy(packed_.data() + row * rowValues, values + row * stride,
                  rowValues * sizeof(float));
    }
    NG_TRY(sink(y, rows, std::span<const float>(packed_)));
  }
  return okStatus();
}

}  // namespace noisegen
