#pragma once

// The specialization constants of a render shader: what each selects, and
// the values noisegen's renderer gives them for a plane
// (docs/build-integration.md "Specialization constants"). Each constant only
// picks a code path for the pipeline; none changes a value the shader writes
// for the planes its content describes.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "gen/forms.h"
#include "variant/variant.h"

namespace noisegen {

struct SpecializationConstant {
  std::uint32_t id = 0;
  std::string name;
  std::string type;  // "bool" or "int"
  std::uint32_t defaultValue = 0;
  std::string content;  // what its values select
};

// The shader's constants in id order, ids 0, 1, ... (none for most shaders):
// NG_OBLIQUE_ROWS in templates/main/render.comp and render_shaped_runs.comp,
// NG_WIDE_RUNS in render.comp, NG_FINE_FROM, NG_SHARED_UNTIL and NG_PAIRED_UNTIL in
// render_shaped_runs.comp, NG_LONG_STEPS in templates/simplex/run_walk.glsl.
std::vector<SpecializationConstant> specializationConstants(const Variant& variant,
                                                            ShaderForm form);

// One value per constant for a plane whose pixels step by stepX along a row
// (components past variant.dim ignored): NG_OBLIQUE_ROWS true when the rows
// have y, z or w steps, NG_WIDE_RUNS true along x where cells span 32 pixels
// or more, NG_FINE_FROM the first octave whose cells span fewer than 8
// pixels along x (else the octave count; without derivatives the first under
// 4 where only that keeps the pixel loop to kUnrolledFineOctaves octaves),
// NG_SHARED_UNTIL the first whose cells span less than one, NG_PAIRED_UNTIL
// the first whose cells span less than two; NG_LONG_STEPS true when |stepX|
// is over half a lattice unit.
std::vector<std::uint32_t> specializationFor(const Variant& variant, ShaderForm form,
                                             std::span<const float, 4> stepX);

// Pixels of a row per invocation of the pipeline with these constant values:
// kWideColumnsPerInvocation where render.comp's NG_WIDE_RUNS is set, else
// `columns` (the form's own, render_form.h columnsPerInvocation()).
int columnsPerInvocationFor(const Variant& variant, ShaderForm form,
                            std::span<const std::uint32_t> values, int columns);

}  // namespace noisegen
