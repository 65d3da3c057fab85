// A variant compiled once into a Vulkan pipeline, rendering planes band by
// band: each band of rows is dispatched, read back and handed to a sink
// before the next, so memory stays bounded at any image size.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "compile/compile.h"
#include "run/lookup_textures.h"
#include "run/plane.h"
#include "run/render_form.h"
#include "util/result.h"
#include "variant/variant.h"
#include "vk/compute.h"
#include "vk/context.h"

namespace noisegen {

// Receives rows [y, y + rows) of a render, `rows * width * channels()` floats
// (channels interleaved; one channel for plain noise).
using BandSink = std::function<Status(int y, int rows, std::span<const float> values)>;

struct RenderTimings {
  double generateMs = 0;      // template assembly
  double compileMs = 0;       // glslang (and SPIRV-Tools with -O)
  double pipelineMs = 0;      // shader module and pipeline creation
  double gpuMs = 0;           // sum of dispatch timestamps
  double dispatchWallMs = 0;  // submit to fence, summed over bands
  double bakeMs = 0;          // lookup textures of a texture-based split (bake + upload)
};

class Renderer {
 public:
  // Largest band, in floats: 16 Mi floats = 64 MiB of readback buffer.
  static constexpr std::size_t kMaxBandValues = std::size_t{1} << 24;

  // Texture-based splits (docs/splits.md) read lookup textures: `lookups`
  // when given (e.g. read back from `noisegen bake`'s EXR), else baked here
  // on Vulkan with `split`.
  // `form` picks the render shader (run/render_form.h); automatic chooses by
  // the device's type.
  static Result<Renderer> create(const vk::Context& context, const Variant& variant,
                                 const CompileOptions& options = {}, const SplitOptions& split = {},
                                 std::unique_ptr<LookupTextures> lookups = nullptr,
                                 RenderForm form = RenderForm::automatic);

  // A compiled compute shader with render.comp's interface (push constants
  // NgRenderParams, output buffer at binding 0, tables at binding 1 if it
  // reads them), e.g. a user's function wrapped by `bench --custom`. Only
  // variant.dim (the plane's dimensions and the tables) is read from `variant`.
  static Result<Renderer> createFromSpirv(const vk::Context& context, const SpirvModule& spirv,
                                          const Variant& variant,
                                          std::unique_ptr<LookupTextures> lookups = nullptr);

  Status render(const Plane& plane, const BandSink& sink);

  // Any plane the shader's push constants can describe, e.g. one whose rows
  // run obliquely through the lattice (stepX with y, z or w components),
  // `height` rows from params.firstRow on; params.rows is set per band.
  Status render(const PlaneParams& params, int height, const BandSink& sink);

  // Timings of creation plus every render so far.
  const RenderTimings& timings() const { return timings_; }
  const Variant& variant() const { return spec_; }
  // Values per pixel: outputChannels(variant.shaping, variant.dim).
  int channels() const { return channels_; }
  // The render shader in use: runs or gpu (createFromSpirv: runs).
  RenderForm renderForm() const { return form_; }

 private:
  Renderer() = default;
  Status ensureBuffer(std::size_t values);
  static Result<Renderer> assemble(const vk::Context& context, const SpirvModule& spirv,
                                   const Variant& variant, std::unique_ptr<LookupTextures> lookups,
                                   bool buildKernel);
  // A pipeline and the pixels of a row each of its invocations renders.
  struct Pipeline {
    vk::ComputeKernel* kernel = nullptr;
    int columnsPerInvocation = 1;
  };
  // The pipeline for a plane: kernel_, or for a shader with specialization
  // constants the one specialized for the plane's steps (gen/specialization.h),
  // built on first use.
  Result<Pipeline> pipelineFor(const PlaneParams& params);
  // A pipeline of `spirv` with these constant values, its resources bound.
  Result<std::unique_ptr<vk::ComputeKernel>> makeKernel(
      const SpirvModule& spirv, std::span<const std::uint32_t> specialization) const;
  void bindResources(vk::ComputeKernel& kernel) const;

  const vk::Context* context_ = nullptr;
  Variant spec_;
  int channels_ = 1;
  int columnsPerInvocation_ = 1;  // kColumnsPerInvocation for render.comp's runs
  bool paddedRows_ = false;       // render.comp pads rows to whole runs (channels per pixel)
  RenderForm form_ = RenderForm::runs;
  std::unique_ptr<vk::ComputeKernel> kernel_;  // null for a shader with constants
  // A shader with specialization constants: its SPIR-V, and the pipelines
  // built so far with the constants' values.
  struct Specialized {
    std::vector<std::uint32_t> values;
    std::unique_ptr<vk::ComputeKernel> kernel;
    int columnsPerInvocation = 1;  // NG_WIDE_RUNS doubles render.comp's
  };
  std::optional<SpirvModule> spirv_;
  std::vector<Specialized> specialized_;
  std::unique_ptr<vk::Dispatcher> dispatcher_;
  std::unique_ptr<vk::Buffer> tables_;
  std::unique_ptr<LookupTextures> lookups_;
  std::unique_ptr<vk::Buffer> buffer_;
  std::vector<float> packed_;  // a band without its row padding
  RenderTimings timings_;
};

// Pixels from one row of a band to the next in the output buffer of plain
// noise: the width rounded up to whole runs of kColumnsPerInvocation pixels.
// (Shaped variants in runs write channels floats per pixel of that; those
// rendered a pixel per invocation width * channels floats per row, unpadded.)
int rowStride(int width);

// Rows per band for an image `width` wide with `channels` values per pixel.
int bandRows(int width, int height, int channels = 1);

}  // namespace noisegen
