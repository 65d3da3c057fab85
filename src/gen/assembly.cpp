#include "gen/assembly.h"

#include <algorithm>
#include <array>

#include "variant/registry.h"

namespace noisegen {
namespace {

bool shapedForm(const Variant& variant, ShaderForm form) {
  return isShaped(variant.shaping) && !info(form).shapedMainTemplate.empty();
}

std::string fixed(std::string_view file) { return std::string(file); }

bool shapedRunsForm(const Variant& variant, ShaderForm form) {
  return form == ShaderForm::shader && shapedRuns(variant);
}

std::string fadeFile(const Variant&, ShaderForm) { return "templates/fade.glsl"; }
std::string dimensionsFile(const Variant&, ShaderForm) { return "templates/dimensions.glsl"; }
std::string tablesFile(const Variant&, ShaderForm) { return "templates/tables.glsl"; }
std::string hashFile(const Variant& v, ShaderForm) { return fixed(info(v.hash).templateFile); }
std::string hashSkeletonFile(const Variant& v, ShaderForm) {
  return fixed(info(v.hash).skeletonFile);
}
std::string gradientFile(const Variant& v, ShaderForm) { return fixed(gradientTemplate(v)); }
// Split table reads the corners' gradients from textures, before lattice.glsl.
std::string cornerFile(const Variant& v, ShaderForm form) {
  return form == ShaderForm::bake ? "" : fixed(info(v.split).cornerTemplate);
}
std::string latticeFile(const Variant& v, ShaderForm) {
  return fixed(info(v.family).latticeTemplate);
}

// The family's noise template, "{dim}" replaced by the dimension.
std::string latticeNoiseFile(const Variant& v) {
  std::string file = fixed(info(v.family).noiseTemplate);
  if (const auto at = file.find("{dim}"); at != std::string::npos) {
    file.replace(at, 5, std::to_string(v.dim));
  }
  return file;
}

std::string noiseFile(const Variant& v, ShaderForm form) {
  const SplitInfo& split = info(v.split);
  if (form == ShaderForm::bake) return split.bakeReadsNoise ? latticeNoiseFile(v) : "";
  return split.noiseTemplate.empty() ? latticeNoiseFile(v) : fixed(split.noiseTemplate);
}

// A split that pre-bakes a fractal sum (texture) reads the whole sum from
// its texture; its bake evaluates the sum with the family's own lattice.
bool prebakedFractal(const Variant& v) {
  return v.shaping.fractal != Fractal::none && !info(v.split).prebakedFractalTemplate.empty();
}
bool bakesFractal(const Variant& v, ShaderForm form) {
  return form == ShaderForm::bake && prebakedFractal(v);
}

// The family's own shaped lattice (a split's shaped template, split/shaped.glsl,
// replaces it whole): the shared chain (gradient and value noise), then the
// family's own part.
bool familyShapedLattice(const Variant& v, ShaderForm form) {
  return bakesFractal(v, form) || (shapedForm(v, form) && info(v.split).shapedTemplate.empty());
}
std::string shapingLatticeFile(const Variant& v, ShaderForm form) {
  if (familyShapedLattice(v, form)) return fixed(info(v.family).shapedChainTemplate);
  return shapedForm(v, form) ? fixed(info(v.split).shapedTemplate) : "";
}
std::string shapingCornerFile(const Variant& v, ShaderForm form) {
  return familyShapedLattice(v, form) ? fixed(info(v.family).shapedTemplate) : "";
}
std::string fractalFile(const Variant& v, ShaderForm form) {
  if (bakesFractal(v, form)) return "templates/shaping/fractal.glsl";
  if (!shapedForm(v, form)) return "";
  return prebakedFractal(v) ? fixed(info(v.split).prebakedFractalTemplate)
                            : "templates/shaping/fractal.glsl";
}
std::string patternFile(const Variant& v, ShaderForm form) {
  return shapedForm(v, form) ? "templates/shaping/pattern.glsl" : "";
}
std::string shapedRunsFile(const Variant& v, ShaderForm form) {
  return shapedRunsForm(v, form) ? "templates/shaping/runs.glsl" : "";
}
// The family's own bake template where it has one (value noise's
// factorized texture), else the split's.
std::string bakeTexelFile(const Variant& v, ShaderForm form) {
  if (form != ShaderForm::bake) return "";
  if (bakesFractal(v, form)) return fixed(info(v.split).prebakedFractalBakeTemplate);
  for (const FamilySplit& split : info(v.family).splits) {
    if (split.split == v.split && !split.bakeTemplate.empty()) return fixed(split.bakeTemplate);
  }
  return fixed(info(v.split).bakeTemplate);
}

std::string mainFile(const Variant& v, ShaderForm form);

// The run mains: plain, shaped runs, simplex, cellular and the splits'
// render shader.
bool runMain(const Variant& v, ShaderForm form) {
  static constexpr std::string_view kRunMains[] = {
      "templates/main/render.comp", "templates/main/render_shaped_runs.comp",
      "templates/simplex/render.comp", "templates/cellular/render.comp",
      "templates/split/render.comp"};
  const std::string main = mainFile(v, form);
  return std::ranges::find(kRunMains, main) != std::end(kRunMains);
}

// The run mains read their plane through templates/main/plane.glsl (the push
// constants copied before main's first branch).
std::string planeFile(const Variant& v, ShaderForm form) {
  return runMain(v, form) ? "templates/main/plane.glsl" : "";
}

// The run mains store through templates/main/output.glsl (pairs of vec4s,
// 64-bit with GlslOptions::wideStores).
std::string outputFile(const Variant& v, ShaderForm form) {
  return runMain(v, form) ? "templates/main/output.glsl" : "";
}

// Simplex noise's run main (simplex/render.comp) reads its row polynomials
// and one of two ways to cross a run: walking face by face where kernels
// end with their simplices, exactly located segments where they reach past
// them (a pixel there must get the simplex the reference finds).
bool simplexRunMain(const Variant& v, ShaderForm form) {
  return mainFile(v, form) == "templates/simplex/render.comp";
}
std::string simplexRowsFile(const Variant& v, ShaderForm form) {
  return simplexRunMain(v, form) ? "templates/simplex/run_rows.glsl" : "";
}
std::string simplexRunFile(const Variant& v, ShaderForm form) {
  if (!simplexRunMain(v, form)) return "";
  return simplexKernelEndsWithItsSimplices(v) ? "templates/simplex/run_walk.glsl"
                                              : "templates/simplex/run_segments.glsl";
}

std::string mainFile(const Variant& v, ShaderForm form) {
  const FormInfo& row = info(form);
  if (shapedRunsForm(v, form)) return "templates/main/render_shaped_runs.comp";
  if (shapedForm(v, form)) return fixed(row.shapedMainTemplate);
  // Splits that read filtered textures render one pixel at a time, with
  // their own render shader in both render forms; families without row
  // coefficients (simplex) have their own run form.
  const bool renders = form == ShaderForm::shader || form == ShaderForm::gpuShader;
  if (renders && !ownRenderTemplate(v).empty()) return fixed(ownRenderTemplate(v));
  return fixed(row.mainTemplate);
}

constexpr std::array kSlots{
    AssemblySlot{"fade", fadeFile},
    AssemblySlot{"dimensions", dimensionsFile},
    AssemblySlot{"tables", tablesFile},
    AssemblySlot{"hash", hashFile},
    AssemblySlot{"hash skeleton", hashSkeletonFile},
    AssemblySlot{"gradient", gradientFile},
    AssemblySlot{"corner gradients", cornerFile},
    AssemblySlot{"lattice", latticeFile},
    AssemblySlot{"noise", noiseFile},
    AssemblySlot{"shaping lattice", shapingLatticeFile},
    AssemblySlot{"shaping corner", shapingCornerFile},
    AssemblySlot{"fractal", fractalFile},
    AssemblySlot{"pattern", patternFile},
    AssemblySlot{"shaping runs", shapedRunsFile},
    AssemblySlot{"bake texels", bakeTexelFile},
    AssemblySlot{"plane", planeFile},
    AssemblySlot{"output", outputFile},
    AssemblySlot{"simplex rows", simplexRowsFile},
    AssemblySlot{"simplex run", simplexRunFile},
    AssemblySlot{"main", mainFile},
};

}  // namespace

bool shapedRuns(const Variant& variant) {
  const Shaping& s = variant.shaping;
  if (!isShaped(s) || variant.family != Family::gradient || variant.split != Split::compute)
    return false;
  if (s.fractal == Fractal::none || integerLacunarity(s) == 0) return true;
  double top = 1.0;
  for (int k = 1; k < s.octaves; ++k) top *= integerLacunarity(s);
  return top <= 16777216.0;  // 2^24
}

std::span<const AssemblySlot> assemblySlots() { return kSlots; }

std::string mainTemplate(const Variant& variant, ShaderForm form) {
  return mainFile(variant, form);
}

std::string simplexRunTemplate(const Variant& variant, ShaderForm form) {
  return simplexRunFile(variant, form);
}

std::vector<std::string> templatesFor(const Variant& variant, ShaderForm form) {
  std::vector<std::string> out;
  for (const AssemblySlot& slot : kSlots) {
    std::string file = slot.file(variant, form);
    if (!file.empty()) out.push_back(std::move(file));
  }
  return out;
}

}  // namespace noisegen
