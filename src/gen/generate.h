// Template assembly: Variant -> GLSL. The variant is specialized by a generated
// #define preamble; the templates are concatenated whole. In the shader forms
// each template follows a `#line 1 "templates/..."` directive so that compiler
// errors name the template file and line.
#pragma once

#include <string>
#include <vector>

#include "gen/template_source.h"
#include "util/result.h"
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
// Neighbouring pixels of one row per invocation of the render shader shaped
// for GPUs (templates/main/render_gpu.comp, NG_GPU_COLUMNS), chosen from
// `noisegen stats` (docs/gpu-cost.md).
inline constexpr int kGpuColumnsPerInvocation = 16;

enum class ShaderForm {
  shader,     // a compute shader that fills a buffer with one value per pixel
  evaluator,  // a compute shader that evaluates a buffer of points
  hashProbe,  // a compute shader that writes the lattice hash of each point's cell
  library,    // includable GLSL functions, e.g. float ng_noise3(vec3 p)
  // The render shader shaped for GPUs (templates/main/render_gpu.comp): one
  // pixel per invocation, rows unpadded, values equal to `shader`'s.
  gpuShader,
};

// Layout of split `table`'s textures (templates/split/table.glsl): GPU Gems 2
// ch. 26's optimized layout (2D permutation texture + combined
// permutation-gradient table) or the plain permutation + gradient tables.
enum class TableLayout { gems, plain };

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
};

struct GeneratedGlsl {
  std::string source;                  // the whole GLSL
  std::string name;                    // canonical variant name
  std::vector<std::string> templates;  // every template read, in order
};

// Descriptor bindings of set 0. shader, gpuShader: 0 output buffer, 1 tables.
// evaluator and hashProbe: 0 points, 1 values, 2 tables. library: 0 tables.
// The tables are a uniform buffer laid out as GpuTables (run/tables.h).
int tablesBinding(ShaderForm form);

// Texture-based splits (table, texture, factorized) read combined image
// samplers starting at the binding after the tables: shader 2, evaluator and
// hashProbe 3, library 1 (src/gen/split_glsl.h lists them per split).
int lookupBinding(const GlslOptions& options);

// Whether the variant reads the tables uniform buffer at all.
bool usesTables(const Variant& variant);

// The templates a variant reads, in assembly order.
std::vector<std::string> templatesFor(const Variant& variant, ShaderForm form);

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
