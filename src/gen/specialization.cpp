#include "gen/specialization.h"

#include <cmath>

#include "gen/assembly.h"
#include "variant/registry.h"

namespace noisegen {
namespace {

constexpr std::uint32_t kObliqueRowsId = 0;
constexpr std::uint32_t kSparseFromId = 1;

bool rendersRuns(const Variant& variant, ShaderForm form, std::string_view main) {
  return form == ShaderForm::shader && mainTemplate(variant, form) == main;
}

SpecializationConstant obliqueRows() {
  return {kObliqueRowsId, "NG_OBLIQUE_ROWS", "bool", 0,
          "false: rows along x only (stepX with zero y, z, w; an oblique row is written as NaN); "
          "true: any rows, pixel by pixel (slower)"};
}

SpecializationConstant sparseFrom() {
  return {kSparseFromId, "NG_SPARSE_FROM", "int", 0,
          "the first octave (0 the first) whose cells are smaller than the pixels' spacing "
          "along x, |stepX.x| L^k > 1: those octaves look for the next cell holding a pixel "
          "after each cell, the others take the next cell; any value gives the same output, 0 "
          "suits every plane and the octave count is fastest when no octave is that fine"};
}

// The octave count of a shaped variant's sum (1 without a fractal).
int octaveCount(const Shaping& s) { return s.fractal == Fractal::none ? 1 : s.octaves; }

// As render_shaped_runs.comp tests it: octave k's frequency is the float
// product of k lacunarities.
std::uint32_t firstSparseOctave(const Shaping& s, float stepAlongX) {
  const float step = std::fabs(stepAlongX);
  const float lacunarity = static_cast<float>(s.lacunarity);
  float frequency = 1.0f;
  const int octaves = octaveCount(s);
  for (int k = 0; k < octaves; ++k) {
    if (step * frequency > 1.0f) return static_cast<std::uint32_t>(k);
    frequency *= lacunarity;
  }
  return static_cast<std::uint32_t>(octaves);
}

// Whether runs.glsl takes octave positions along x from x alone
// (NG_RUN_SCALED_X), the path NG_SPARSE_FROM applies to: no fractal, or a
// power-of-two lacunarity.
bool scaledAlongX(const Shaping& s) {
  if (s.fractal == Fractal::none) return true;
  const int l = integerLacunarity(s);
  return l > 0 && (l & (l - 1)) == 0;
}

}  // namespace

std::vector<SpecializationConstant> specializationConstants(const Variant& variant,
                                                            ShaderForm form) {
  if (rendersRuns(variant, form, "templates/main/render.comp")) return {obliqueRows()};
  if (rendersRuns(variant, form, "templates/main/render_shaped_runs.comp")) {
    return {obliqueRows(), sparseFrom()};
  }
  return {};
}

std::vector<std::uint32_t> specializationFor(const Variant& variant, ShaderForm form,
                                             std::span<const float, 4> stepX) {
  bool oblique = false;
  for (int axis = 1; axis < variant.dim; ++axis) oblique = oblique || stepX[axis] != 0.0f;
  std::vector<std::uint32_t> values;
  for (const SpecializationConstant& constant : specializationConstants(variant, form)) {
    if (constant.id == kObliqueRowsId) {
      values.push_back(oblique ? 1u : 0u);
    } else if (constant.id == kSparseFromId && !oblique && scaledAlongX(variant.shaping)) {
      values.push_back(firstSparseOctave(variant.shaping, stepX[0]));
    } else {
      // Unused by the path the other constants select: the default, so that
      // no second pipeline of the same code is built.
      values.push_back(constant.defaultValue);
    }
  }
  return values;
}

}  // namespace noisegen
