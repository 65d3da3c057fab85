// Noise at arbitrary points on Vulkan (`noisegen eval --backend vulkan`, and
// the GPU-versus-CPU tests). Points are split into cell and fraction on the
// CPU, as in docs/variants.md.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "gen/generate.h"
#include "ref/reference.h"
#include "run/lookup_textures.h"
#include "util/result.h"
#include "variant/variant.h"
#include "vk/compute.h"
#include "vk/context.h"

namespace noisegen {

class Evaluator {
 public:
  // Points per dispatch; larger batches run in several.
  static constexpr std::size_t kBatch = std::size_t{1} << 20;

  // `form` is ShaderForm::evaluator (noise values) or ShaderForm::hashProbe
  // (the lattice hash of each point's cell). Texture-based splits bake their
  // lookup textures with `split` (docs/splits.md).
  static Result<Evaluator> create(const vk::Context& context, const Variant& variant,
                                  ShaderForm form = ShaderForm::evaluator,
                                  const SplitOptions& split = {});

  // channels() floats per point (one for plain noise), in order. The
  // fraction is rounded to float, as the shader sees it.
  Result<std::vector<float>> evaluate(std::span<const ref::LatticePoint> points);

  // Values per point: outputChannels(variant.shaping, variant.dim) for the
  // evaluator form, 1 for hashProbe.
  int channels() const { return channels_; }

  // The raw 32-bit output words (hashes, for a hashProbe evaluator).
  Result<std::vector<std::uint32_t>> evaluateWords(std::span<const ref::LatticePoint> points);

 private:
  Evaluator() = default;

  int dim_ = 3;
  int channels_ = 1;
  std::unique_ptr<vk::ComputeKernel> kernel_;
  std::unique_ptr<vk::Dispatcher> dispatcher_;
  std::unique_ptr<vk::Buffer> points_;
  std::unique_ptr<vk::Buffer> values_;
  std::unique_ptr<vk::Buffer> tables_;
  std::unique_ptr<LookupTextures> lookups_;
};

}  // namespace noisegen
