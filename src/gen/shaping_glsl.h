// The shaped variants' part of template assembly (docs/shaping.md): which
// templates they read and the #defines that specialize templates/shaping/.
// Plain variants get nothing from here, so their GLSL is unchanged.
#pragma once

#include <string>
#include <vector>

#include "gen/generate.h"
#include "variant/variant.h"

namespace noisegen {

// For a shaped spec: the templates/shaping/ files before the main template,
// and the shaped main template (render_shaped.comp, eval_shaped.comp,
// library_shaped.glsl) in place of the plain one. Plain specs: unchanged.
std::vector<std::string> withShapingTemplates(const Variant& variant, ShaderForm form,
                                              std::vector<std::string> templates);

// The #define lines for templates/shaping/ ("" for a plain variant).
std::string shapingPreamble(const Variant& variant, const GlslOptions& options);

// A float literal GLSL reads back as float(value): "2.0", "0.5", "1e-05".
std::string glslFloat(double value);

}  // namespace noisegen
