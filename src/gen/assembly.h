// Template assembly as a table: the slots of a generated shader in order,
// each filled by the registry row that owns it (templates/README.md states
// what each slot's template must define). generateGlsl() concatenates the
// files of the slots a variant fills, after its #define preamble.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "gen/forms.h"
#include "variant/variant.h"

namespace noisegen {

struct AssemblySlot {
  std::string_view name;
  // The template this slot holds for `variant` in `form`; "" leaves it empty.
  std::string (*file)(const Variant& variant, ShaderForm form);
};

std::span<const AssemblySlot> assemblySlots();

// Whether the shader form of a shaped variant renders runs of
// kColumnsPerInvocation pixels (templates/main/render_shaped_runs.comp, the
// row coefficients of templates/shaping/runs.glsl) rather than a pixel per
// invocation (render_shaped.comp): gradient noise with an exact split, while
// L^(octaves - 1) of an integer lacunarity stays at or below 2^24 (runs.glsl
// takes floor(L^k F) as an exact float).
bool shapedRuns(const Variant& variant);

// The main template a variant's `form` ends with (templates/main/...), e.g.
// templates/main/render.comp for the run form of plain lattice noise.
std::string mainTemplate(const Variant& variant, ShaderForm form);

// Simplex noise's way across a run (templates/simplex/run_walk.glsl or
// run_segments.glsl) where the form renders with simplex/render.comp, else "".
std::string simplexRunTemplate(const Variant& variant, ShaderForm form);

// The templates a variant reads in `form`, in assembly order. For the bake
// form, `variant.split` names the split whose lookup texture is baked.
std::vector<std::string> templatesFor(const Variant& variant, ShaderForm form);

}  // namespace noisegen
