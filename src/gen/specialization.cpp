#include "gen/specialization.h"

#include <cmath>
#include <string>

#include "gen/assembly.h"
#include "gen/generate.h"
#include "variant/registry.h"

namespace noisegen {
namespace {

constexpr std::uint32_t kObliqueRowsId = 0;
// render.comp's second constant (templates/main/render.comp).
constexpr std::uint32_t kWideRunsId = 1;
constexpr std::uint32_t kFineFromId = 1;
constexpr std::uint32_t kSharedUntilId = 2;
constexpr std::uint32_t kPairedUntilId = 3;
// The simplex walk's only constant (templates/simplex/run_walk.glsl).
constexpr std::uint32_t kLongStepsId = 0;

// Beyond this many lattice units per pixel the simplex walk also crosses
// simplices between pixels (about four faces per lattice unit in 3D, each
// crossing about a corner's cost), and locating each pixel on its own costs
// less (docs/performance.md, "Simplex: a walk through the faces").
constexpr float kSimplexLongStep = 0.5f;

// Cells spanning at least this many pixels along x let render.comp's runs
// of 32 pixels pay for themselves: each pass over a cell evaluates every
// pixel of the run, so a run crossing more cells costs more passes of twice
// the pixels (JIT instructions per 512x512 render, 16 -> 32 pixels per run,
// docs/performance.md: 256 pixels per cell 5.34 -> 4.50, 64 5.72 -> 5.09,
// 16 7.23 -> 7.45, 4 13.29 -> 16.88).
constexpr float kWideRunPixelsPerCell = 32.0f;

// Once an octave's cells span fewer than this many pixels, the pixel loop
// pays for itself: each pixel sets its cell up (an octave of two pixels or
// more per cell one face per two pixels, ng_octave_pair_shared), where a
// cell at a time evaluates all 16 pixels of the run per cell
// (docs/performance.md: 2 before the fine passes were written out and the
// corner faces summed; 8 since, 6 octaves 27.34 -> 23.52 million
// instructions, with derivatives 71.20 -> 52.29, 5 with derivatives 50.15 ->
// 44.15). Without derivatives an octave of 4 to 8 pixels per cell waited
// for a finer one to open the loop until the faces' residues were stepped
// (eighth session): joining it at once, 5 octaves 19.59 -> 17.99, 6 23.13 ->
// 21.79, 8 34.07 -> 32.71.
constexpr float kFinePixelsPerCell = 8.0f;
// Unless, without derivatives, that puts more octaves in the pixel loop than
// it writes out (kUnrolledFineOctaves) and starting it at an octave under 4
// pixels per cell does not: the written-out loop costs less (JIT
// instructions, 9 octaves at the defaults 42.92 -> 40.09 million, 8 at 1/32
// of a lattice unit per pixel 42.57 -> 39.22; with derivatives 9 octaves
// 91.47 against 91.91, so they keep the pixel loop from 8).
constexpr float kFinePixelsPerCellUnrolled = 4.0f;

bool rendersRuns(const Variant& variant, ShaderForm form, std::string_view main) {
  return form == ShaderForm::shader && mainTemplate(variant, form) == main;
}

SpecializationConstant obliqueRows() {
  return {kObliqueRowsId, "NG_OBLIQUE_ROWS", "bool", 0,
          "false: rows along x only (stepX with zero y, z, w; an oblique row is written as NaN); "
          "true: any rows, pixel by pixel (slower)"};
}

SpecializationConstant wideRuns() {
  return {kWideRunsId, "NG_WIDE_RUNS", "bool", 0,
          "false: each invocation renders " + std::to_string(kColumnsPerInvocation) +
              " neighbouring pixels of a row; true: " + std::to_string(kWideColumnsPerInvocation) +
              ", so the dispatch needs ceil(width / " +
              std::to_string(kLocalSizeX * kWideColumnsPerInvocation) +
              ") workgroups along x (rows stay padded to " + std::to_string(kColumnsPerInvocation) +
              "); the values are the same, and noisegen picks true for rows along x whose cells "
              "span " +
              std::to_string(static_cast<int>(kWideRunPixelsPerCell)) +
              " pixels or more (|stepX.x| <= 1/" +
              std::to_string(static_cast<int>(kWideRunPixelsPerCell)) + ")"};
}

SpecializationConstant fineFrom() {
  return {kFineFromId, "NG_FINE_FROM", "int", 0,
          "octaves before this one (0 the first) render a cell at a time, those from it on a "
          "pixel at a time; any value gives the same output, 0 (the default) costs at most what "
          "one pixel per invocation does, and noisegen picks the first octave whose cells span "
          "fewer than " +
              std::to_string(static_cast<int>(kFinePixelsPerCell)) +
              " pixels along x (|stepX.x| L^k > 1/" +
              std::to_string(static_cast<int>(kFinePixelsPerCell)) +
              "), or the octave count if none does; without derivatives, where that puts more "
              "than " +
              std::to_string(kUnrolledFineOctaves) +
              " octaves in the pixel loop and the first octave under " +
              std::to_string(static_cast<int>(kFinePixelsPerCellUnrolled)) +
              " pixels would not, that one"};
}

SpecializationConstant sharedUntil() {
  return {kSharedUntilId, "NG_SHARED_UNTIL", "int", 0,
          "pixel-at-a-time octaves before this one take the previous pixel's cell faces, one "
          "face set up per pixel instead of two: valid while the octave's cells span a pixel or "
          "more (|stepX.x| L^k <= 1), NaN where a plane breaks that; 0 (the default) shares "
          "none, and noisegen picks the first octave whose cells span less than a pixel"};
}

SpecializationConstant pairedUntil() {
  return {kPairedUntilId, "NG_PAIRED_UNTIL", "int", 0,
          "sharing octaves before this one set up one face per pass of two pixels instead of "
          "one per pixel: valid while the octave's cells span two pixels or more (|stepX.x| L^k "
          "<= 1/2), NaN where a plane breaks that; 0 (the default) pairs none, and noisegen "
          "picks the first octave whose cells span less than two pixels"};
}

SpecializationConstant longSteps() {
  return {kLongStepsId, "NG_LONG_STEPS", "bool", 0,
          "false: a run walks from simplex to simplex through the faces its row crosses, its "
          "passes growing with the step; true: each pixel is located and summed on its own; the "
          "values agree to float rounding, and noisegen picks true where a pixel's step is longer "
          "than half a lattice unit (kSimplexLongStep)"};
}

// Simplex noise's run main with the walk (both render forms).
bool walksSimplexRuns(const Variant& variant, ShaderForm form) {
  return simplexRunTemplate(variant, form) == "templates/simplex/run_walk.glsl";
}

// The octave count of a shaped variant's sum (1 without a fractal).
int octaveCount(const Shaping& s) { return s.fractal == Fractal::none ? 1 : s.octaves; }

// The first octave whose cells span fewer than pixelsPerCell pixels along x
// (|step| L^k pixelsPerCell > 1), the octave count if none does; octave k's
// frequency as render_shaped_runs.comp steps it, the float product of k
// lacunarities, so the shader's own test of the sharing octaves agrees.
std::uint32_t firstOctaveFinerThan(const Shaping& s, float stepAlongX, float pixelsPerCell) {
  const float step = std::fabs(stepAlongX);
  const float lacunarity = static_cast<float>(s.lacunarity);
  float frequency = 1.0f;
  const int octaves = octaveCount(s);
  for (int k = 0; k < octaves; ++k) {
    if (step * frequency * pixelsPerCell > 1.0f) return static_cast<std::uint32_t>(k);
    frequency *= lacunarity;
  }
  return static_cast<std::uint32_t>(octaves);
}

// Whether runs.glsl takes octave positions along x from x alone
// (NG_RUN_SCALED_X), the path NG_FINE_FROM applies to: no fractal, or a
// power-of-two lacunarity.
bool scaledAlongX(const Shaping& s) {
  if (s.fractal == Fractal::none) return true;
  const int l = integerLacunarity(s);
  return l > 0 && (l & (l - 1)) == 0;
}

// NG_FINE_FROM for a plane along x: the first octave whose cells span fewer
// than kFinePixelsPerCell pixels, or kFinePixelsPerCellUnrolled's (above).
std::uint32_t fineFromFor(const Shaping& s, float stepAlongX) {
  const std::uint32_t fine = firstOctaveFinerThan(s, stepAlongX, kFinePixelsPerCell);
  const auto fineOctaves = [&](std::uint32_t from) {
    return octaveCount(s) - static_cast<int>(from);
  };
  if (s.derivatives || fineOctaves(fine) <= kUnrolledFineOctaves) return fine;
  const std::uint32_t later = firstOctaveFinerThan(s, stepAlongX, kFinePixelsPerCellUnrolled);
  return fineOctaves(later) <= kUnrolledFineOctaves ? later : fine;
}

}  // namespace

std::vector<SpecializationConstant> specializationConstants(const Variant& variant,
                                                            ShaderForm form) {
  if (rendersRuns(variant, form, "templates/main/render.comp")) return {obliqueRows(), wideRuns()};
  if (walksSimplexRuns(variant, form)) return {longSteps()};
  if (rendersRuns(variant, form, "templates/main/render_shaped_runs.comp")) {
    return {obliqueRows(), fineFrom(), sharedUntil(), pairedUntil()};
  }
  return {};
}

std::vector<std::uint32_t> specializationFor(const Variant& variant, ShaderForm form,
                                             std::span<const float, 4> stepX) {
  if (walksSimplexRuns(variant, form)) {
    float squared = 0.0f;
    for (int axis = 0; axis < variant.dim; ++axis) squared += stepX[axis] * stepX[axis];
    return {squared > kSimplexLongStep * kSimplexLongStep ? 1u : 0u};
  }
  bool oblique = false;
  for (int axis = 1; axis < variant.dim; ++axis) oblique = oblique || stepX[axis] != 0.0f;
  const bool plainRuns = rendersRuns(variant, form, "templates/main/render.comp");
  std::vector<std::uint32_t> values;
  for (const SpecializationConstant& constant : specializationConstants(variant, form)) {
    if (constant.id == kObliqueRowsId) {
      values.push_back(oblique ? 1u : 0u);
    } else if (plainRuns && constant.id == kWideRunsId) {
      values.push_back(!oblique && std::fabs(stepX[0]) * kWideRunPixelsPerCell <= 1.0f ? 1u : 0u);
    } else if (constant.id == kFineFromId && !oblique && scaledAlongX(variant.shaping)) {
      values.push_back(fineFromFor(variant.shaping, stepX[0]));
    } else if (constant.id == kSharedUntilId && !oblique && scaledAlongX(variant.shaping)) {
      values.push_back(firstOctaveFinerThan(variant.shaping, stepX[0], 1.0f));
    } else if (constant.id == kPairedUntilId && !oblique && scaledAlongX(variant.shaping)) {
      values.push_back(firstOctaveFinerThan(variant.shaping, stepX[0], 2.0f));
    } else {
      // Unused by the path the other constants select: the default, so that
      // no second pipeline of the same code is built.
      values.push_back(constant.defaultValue);
    }
  }
  return values;
}

int columnsPerInvocationFor(const Variant& variant, ShaderForm form,
                            std::span<const std::uint32_t> values, int columns) {
  if (!rendersRuns(variant, form, "templates/main/render.comp")) return columns;
  return values.size() > kWideRunsId && values[kWideRunsId] != 0 ? kWideColumnsPerInvocation
                                                                 : columns;
}

}  // namespace noisegen
