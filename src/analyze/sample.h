// The samples noisegen analyze measures, rendered on the device through the
// same Renderer as `noisegen render`, so every variant the registry accepts
// (every family, hash, split and shaping option) is measured the same way.
#pragma once

#include <vector>

#include <glm/vec4.hpp>

#include "run/lookup_textures.h"
#include "util/result.h"
#include "variant/variant.h"
#include "vk/context.h"

namespace noisegen::analyze {

struct SampleOptions {
  int width = 2048;
  int height = 2048;
  int slices = 4;
  double scale = 1.0 / 16.0;  // lattice units per pixel
  glm::dvec4 origin{0.0, 0.0, 0.5, 0.5};
  int maxPeriod = 1024;  // lattice units the period search covers
};

// Slice k lies at origin + k * kSliceStep (only the variant's dimensions
// count): other cells in x and y, other z and w, away from lattice planes.
inline constexpr glm::dvec4 kSliceStep{37.0, 53.0, 7.0, 3.0};
// The period strips: 4 samples per lattice unit, 2 * maxPeriod units long,
// kStrips of them, 1.375 units apart, starting 0.3 off the lattice line.
inline constexpr double kStripScale = 0.25;
inline constexpr int kStrips = 16;

struct Sample {
  int width = 0;
  int height = 0;
  double scale = 0;
  bool rowsOnly = false;                   // 1D: each row continues the signal of the one before
  std::vector<glm::dvec4> origins;         // per slice
  std::vector<std::vector<float>> slices;  // the value (first channel) of each slice
  std::vector<std::vector<float>> seedSlices;  // the same slices at seed + 1
  std::uint32_t otherSeed = 1;
  std::vector<std::vector<float>> stripsX;  // along x
  std::vector<std::vector<float>> stripsY;  // along y (dims 2-4)
  double stripScale = kStripScale;
};

// The pixel row j of a 1D sample starts this many lattice units after row
// j - 1: a whole number, so every row meets the lattice at the same pixels.
double rowAdvance1d(int width, double scale);

Result<Sample> renderSample(const vk::Context& context, const Variant& variant,
                            const SampleOptions& options, const SplitOptions& split = {});

}  // namespace noisegen::analyze
