// The shaped variants' part of template assembly (docs/shaping.md): the
// #defines that specialize templates/shaping/ (gen/assembly.cpp places the
// templates).
// Plain variants get nothing from here, so their GLSL is unchanged.
#pragma once

#include <string>
#include <vector>

#include "gen/generate.h"
#include "variant/variant.h"

namespace noisegen {

// The #define lines for templates/shaping/ ("" for a plain variant).
std::string shapingPreamble(const Variant& variant, const GlslOptions& options);

// A float literal GLSL reads back as float(value): "2.0", "0.5", "1e-05".
std::string glslFloat(double value);

}  // namespace noisegen
