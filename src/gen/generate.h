// Template assembly: Variant -> GLSL. The variant is specialized by a generated
// #define preamble; the templates are concatenated whole. In the shader forms
// each template follows a `#line 1 "templates/..."` directive so that compiler
// errors name the template file and line.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "gen/assembly.h"
#include "gen/forms.h"
#include "gen/template_source.h"
#include "util/result.h"
#include "variant/registry.h"
#include "variant/variant.h"

namespace noisegen {

// The compute shader's workgroup shape; the dispatcher reads it from here.
inline constexpr int kLocalSizeX = 16;
inline constexpr int kLocalSizeY = 16;
inline constexpr int kEvalLocalSize = 64;
// Neighbouring pixels of one row that one render invocation computes
// (templates/main/render.comp, which assumes 16): a workgroup covers
// kLocalSizeX * kColumnsPerInvocation columns.
inline constexpr int kColumnsPerInvocation = 16;
// render.comp's runs where cells span 32 pixels or more (specialization
// constant NG_WIDE_RUNS, gen/specialization.h): two runs' pixels.
inline constexpr int kWideColumnsPerInvocation = 2 * kColumnsPerInvocation;
// Shaped noise in runs (templates/main/render_shaped_runs.comp) writes its
// pixel loop out while at most this many octaves render a pixel at a time:
// unrolled, 5 such octaves compiled in about 0.25 s more than the loop on
// this project's machine, 11 in 4 s more or worse (docs/performance.md).
inline constexpr int kUnrolledFineOctaves = 4;
// Neighbouring pixels of one row per invocation of the render shader shaped
// for GPUs (templates/main/render_gpu.comp, NG_GPU_COLUMNS), chosen from
// `noisegen stats` (docs/gpu-cost.md).
inline constexpr int kGpuColumnsPerInvocation = 16;

struct GlslOptions {
  ShaderForm form = ShaderForm::shader;
  // Library form: public functions are <prefix>noise<dim> and
  // <prefix>noise<dim>_cell.
  std::string prefix = "ng_";
  // Where the tables uniform buffer goes (variants reading perm or sphere
  // tables); -1 picks the form's default (tablesBinding()).
  int tablesSet = 0;
  int tablesBinding = -1;
  // Texture-based splits: the first lookup texture's binding in set
  // tablesSet; -1 picks the tables binding + 1 (lookupBinding()).
  int lookupBinding = -1;
  TableLayout tableLayout = TableLayout::gems;
  // Library form (`emit --set/--binding NAME=N`): the set and binding of one
  // resource by name ("tables", "factor", "perm2d", ...: gen/library_form.h).
  std::map<std::string, int> sets;
  std::map<std::string, int> bindings;
  // Shader form, run mains (templates/main/output.glsl): store two floats as
  // one 64-bit integer (NG_WIDE_STORES; needs the device's shaderInt64).
  // noisegen's renderer sets it on devices with shaderInt64; emitted shaders
  // keep vec4 stores unless asked.
  bool wideStores = false;
};

struct GeneratedGlsl {
  std::string source;                  // the whole GLSL
  std::string name;                    // canonical variant name
  std::vector<std::string> templates;  // every template read, in order
};

// Descriptor bindings of set 0 (gen/forms.h): each form's own, then the
// tables (a uniform buffer laid out as GpuTables, run/tables.h), then the
// lookup textures. shader: 0 output buffer, 1 tables. evaluator and
// hashProbe: 0 points, 1 values, 2 tables. library: 0 tables.
// Texture-based splits (table, texture, factorized) read combined image
// samplers starting at the binding after the tables: shader 2, evaluator and
// hashProbe 3, library 1 (src/gen/split_glsl.h lists them per split).
int lookupBinding(const GlslOptions& options);

// Whether the variant reads the tables uniform buffer at all.
bool usesTables(const Variant& variant);

// A name as a GLSL macro suffix: "mod61" -> "MOD61".
std::string macroName(std::string_view name);

// The #define lines that specialize the templates for `variant`.
std::string definePreamble(const Variant& variant, const GlslOptions& options);

// The command line that reproduces this output, for the header comment.
std::string reproduceCommand(const Variant& variant, const GlslOptions& options);

Result<GeneratedGlsl> generateGlsl(const Variant& variant, const GlslOptions& options,
                                   const TemplateSource& source = TemplateSource::embedded());

inline Result<GeneratedGlsl> generateGlsl(
    const Variant& variant, ShaderForm form,
    const TemplateSource& source = TemplateSource::embedded()) {
  GlslOptions options;
  options.form = form;
  return generateGlsl(variant, options, source);
}

}  // namespace noisegen
