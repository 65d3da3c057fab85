#include "gen/forms.h"

#include <algorithm>
#include <array>

namespace noisegen {
namespace {

constexpr std::array kRenderBindings{FormBinding{BindingKind::storageBuffer, "NgOutput"}};
constexpr std::array kEvalBindings{FormBinding{BindingKind::storageBuffer, "NgPoints"},
                                   FormBinding{BindingKind::storageBuffer, "NgValues"}};
constexpr std::array kBakeBindings{FormBinding{BindingKind::storageBuffer, "NgTexels"}};

constexpr std::array kForms{
    FormInfo{ShaderForm::shader, "shader", "a compute shader that fills a buffer with the plane",
             "templates/main/render.comp", "templates/main/render_shaped.comp", kRenderBindings,
             true},
    FormInfo{ShaderForm::library,
             "library",
             "includable functions such as float ng_noise3(vec3)",
             "templates/main/library.glsl",
             "templates/main/library_shaped.glsl",
             {},
             true},
    FormInfo{ShaderForm::evaluator, "evaluator", "values at a buffer of points",
             "templates/main/eval.comp", "templates/main/eval_shaped.comp", kEvalBindings, false},
    FormInfo{ShaderForm::hashProbe, "hash-probe", "the lattice hash of each point's cell",
             "templates/main/hash_probe.comp", "", kEvalBindings, false},
    FormInfo{ShaderForm::bake, "bake", "the texels of a lookup texture", "templates/main/bake.comp",
             "", kBakeBindings, false},
    // Shaped variants already render one pixel per invocation: the same
    // shaped main as `shader`. `emit --render-form gpu` emits it.
    FormInfo{ShaderForm::gpuShader, "gpu-shader", "the render shader shaped for GPUs",
             "templates/main/render_gpu.comp", "templates/main/render_shaped.comp", kRenderBindings,
             false},
};

// shader and library lead the table, in that order.
constexpr std::size_t kEmittedForms = 2;

}  // namespace

std::span<const FormInfo> forms() { return kForms; }

const FormInfo& info(ShaderForm form) {
  return *std::find_if(kForms.begin(), kForms.end(),
                       [&](const FormInfo& row) { return row.value == form; });
}

std::span<const FormInfo> emittedForms() {
  return std::span<const FormInfo>(kForms).first(kEmittedForms);
}

int tablesBinding(ShaderForm form) { return static_cast<int>(info(form).bindings.size()); }

}  // namespace noisegen
