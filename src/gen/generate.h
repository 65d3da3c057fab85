// Template assembly: Spec -> GLSL. The variant is specialized by a generated
// #define preamble; the templates are concatenated whole. In the shader forms
// each template follows a `#line 1 "templates/..."` directive so that compiler
// errors name the template file and line.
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
// Neighbouring pixels of one row that one render invocation computes
// (templates/main/render.comp, which assumes 16): a workgroup covers
// kLocalSizeX * kColumnsPerInvocation columns.
inline constexpr int kColumnsPerInvocation = 16;

enum class ShaderForm {
  shader,     // a compute shader that fills a buffer with one value per pixel
  evaluator,  // a compute shader that evaluates a buffer of points
  hashProbe,  // a compute shader that writes the lattice hash of each point's cell
  library,    // includable GLSL functions, e.g. float ng_noise3(vec3 p)
};

struct GlslOptions {
  ShaderForm form = ShaderForm::shader;
  // Library form: public functions are <prefix>noise<dim> and
  // <prefix>noise<dim>_cell.
  std::string prefix = "ng_";
  // Where the tables uniform buffer goes (variants reading perm or sphere
  // tables); -1 picks the form's default (tablesBinding()).
  int tablesSet = 0;
  int tablesBinding = -1;
};

struct GeneratedGlsl {
  std::string source;                  // the whole GLSL
  std::string name;                    // canonical variant name
  std::vector<std::string> templates;  // every template read, in order
};

// Descriptor bindings of set 0. shader: 0 output buffer, 1 tables.
// evaluator and hashProbe: 0 points, 1 values, 2 tables. library: 0 tables.
// The tables are a uniform buffer laid out as GpuTables (run/tables.h).
int tablesBinding(ShaderForm form);

// Whether the variant reads the tables uniform buffer at all.
bool usesTables(const Spec& spec);

// The templates a variant reads, in assembly order.
std::vector<std::string> templatesFor(const Spec& spec, ShaderForm form);

// The #define lines that specialize the templates for `spec`.
std::string definePreamble(const Spec& spec, const GlslOptions& options);

// The command line that reproduces this output, for the header comment.
std::string reproduceCommand(const Spec& spec, const GlslOptions& options);

Result<GeneratedGlsl> generateGlsl(const Spec& spec, const GlslOptions& options,
                                   const TemplateSource& source = TemplateSource::embedded());

inline Result<GeneratedGlsl> generateGlsl(const Spec& spec, ShaderForm form,
                                          const TemplateSource& source = TemplateSource::embedded()) {
  GlslOptions options;
  options.form = form;
  return generateGlsl(spec, options, source);
}

}  // namespace noisegen
