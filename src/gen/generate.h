// Template assembly: Spec -> GLSL. The variant is specialized by a generated
// #define preamble; the templates are concatenated whole, each after a
// `#line 1 "templates/..."` directive so that compiler errors name the
// template file and line.
#pragma once

#include <string>
#include <vector>

#include "gen/template_source.h"
#include "spec/spec.h"
#include "util/result.h"

namespace noisegen {

// The compute shader's workgroup shape; the dispatcher reads it from here.
inline constexpr int kLocalSizeX = 16;
inline constexpr int kLocalSizeY = 16;
inline constexpr int kEvalLocalSize = 64;

enum class ShaderForm {
  shader,     // a compute shader that fills a buffer with one value per pixel
  evaluator,  // a compute shader that evaluates a buffer of points
  hashProbe,  // a compute shader that writes the lattice hash of each point's cell
};

struct GeneratedGlsl {
  std::string source;                  // the whole GLSL, #version first
  std::string name;                    // canonical variant name
  std::vector<std::string> templates;  // every template read, in order
};

// Descriptor bindings of set 0. shader: 0 output buffer, 1 tables.
// evaluator and hashProbe: 0 points, 1 values, 2 tables. The tables are a
// uniform buffer laid out as GpuTables (run/tables.h).
int tablesBinding(ShaderForm form);

// The templates a variant reads, in assembly order.
std::vector<std::string> templatesFor(const Spec& spec, ShaderForm form);

// The #define lines that specialize the templates for `spec`.
std::string definePreamble(const Spec& spec, ShaderForm form);

Result<GeneratedGlsl> generateGlsl(const Spec& spec, ShaderForm form,
                                   const TemplateSource& source = TemplateSource::embedded());

}  // namespace noisegen
