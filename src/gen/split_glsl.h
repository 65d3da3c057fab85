// GLSL for the texture-based splits (docs/splits.md): which noise core a
// split reads, the defines that place its samplers, and the compute shader
// that bakes its lookup textures (templates/main/bake.comp).
#pragma once

#include <string>
#include <vector>

#include "gen/generate.h"
#include "gen/template_source.h"
#include "util/result.h"
#include "variant/variant.h"

namespace noisegen {

// NG_SPLIT_PERIOD, NG_LOOKUP_SET and NG_LOOKUP_BINDING for texture-based splits;
// empty for compute, so its output does not change.
std::string splitDefines(const Variant& variant, const GlslOptions& options);

// The lookup textures the split's shader samples, in binding order from
// lookupBinding(): "noise" (texture), "factor" (factorized), tables of split
// table ("perm2d", "permgrad", "grad", "perm" by dimension and layout).
std::vector<std::string> lookupTextureNames(const Variant& variant, TableLayout layout);

// The bake shader for one lookup texture of `variant`'s split: `bakeVariant` is the
// variant whose ng_bake_texel() is evaluated (for `texture`, the compute
// variant that is baked; for `factorized`, the variant at seed 0).
// `channels` is 1, 2 or 4; `half` packs the texels as 16-bit floats.
struct BakeShader {
  Variant bakeVariant;
  int channels = 1;
  bool half = false;
  // Split table: which table (NG_BAKE_TABLE of templates/split/table_bake.glsl).
  int table = -1;
};
Result<GeneratedGlsl> generateBakeGlsl(const BakeShader& shader,
                                       const TemplateSource& source = TemplateSource::embedded());

}  // namespace noisegen
