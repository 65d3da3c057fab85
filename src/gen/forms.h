// The shader forms noisegen generates, as one table: each form's main
// template (plain and shaped), the descriptor bindings it declares before the
// tables uniform buffer, and whether `emit --as` offers it. The tables buffer
// takes the binding after the form's own, and a texture-based split's lookup
// textures the bindings after that.
#pragma once

#include <optional>
#include <span>
#include <string_view>

namespace noisegen {

enum class ShaderForm {
  shader,     // a compute shader that fills a buffer with one value per pixel
  evaluator,  // a compute shader that evaluates a buffer of points
  hashProbe,  // a compute shader that writes the lattice hash of each point's cell
  library,    // includable GLSL functions, e.g. float ng_noise3(vec3 p)
  bake,       // a compute shader that writes the texels of a lookup texture
  // The render shader shaped for GPUs (templates/main/render_gpu.comp): runs
  // of NG_GPU_COLUMNS pixels with a store per value, rows unpadded, values
  // equal to `shader`'s (run/render_form.h).
  gpuShader,
};

enum class BindingKind { storageBuffer, uniformBuffer, sampledImage };

// A binding of set 0 that a form declares itself (its inputs and outputs).
struct FormBinding {
  BindingKind kind;
  std::string_view block;  // the GLSL block name
};

struct FormInfo {
  ShaderForm value;
  std::string_view name;
  std::string_view description;
  std::string_view mainTemplate;
  // The main template of shaped variants (docs/shaping.md); "" when shaped
  // variants do not come in this form.
  std::string_view shapedMainTemplate;
  // Bindings 0, 1, ... of set 0; the tables uniform buffer follows.
  std::span<const FormBinding> bindings;
  // `emit --as NAME` offers the form.
  bool emitted;
};

std::span<const FormInfo> forms();
const FormInfo& info(ShaderForm form);

// The forms `emit --as` offers (shader, library).
std::span<const FormInfo> emittedForms();

// The tables uniform buffer's default binding: right after the form's own.
int tablesBinding(ShaderForm form);

}  // namespace noisegen
