// Which render shader a Renderer compiles. render.comp's runs of 16 pixels
// per invocation were tuned for lavapipe, which runs both sides of every
// branch and pays per invocation; a GPU wants occupancy, and gets
// render_gpu.comp: a store per value, rows unpadded. Both give the same values
// for plain noise (tests/gpu/render_form_test.cpp; shaped variants within
// float rounding, tests/gpu/render_shaped_runs_test.cpp); docs/gpu-cost.md has the compiler
// statistics behind the choice.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "gen/generate.h"
#include "variant/variant.h"
#include "vk/context.h"

namespace noisegen {

enum class RenderForm {
  automatic,  // runs on a CPU device, gpu on every other
  runs,       // templates/main/render.comp: 16 neighbouring pixels per invocation
  gpu,        // templates/main/render_gpu.comp: runs with a store per value
};

// "auto", "runs", "gpu".
std::string_view renderFormName(RenderForm form);
std::optional<RenderForm> findRenderForm(std::string_view name);
std::string joinedRenderFormNames();

// `requested` unless it is automatic; then runs for a device of type "cpu"
// (lavapipe) and gpu for any other (discrete, integrated, virtual GPUs).
RenderForm resolveRenderForm(RenderForm requested, const vk::DeviceInfo& device);

// The generated shader of a resolved form: ShaderForm::shader for runs,
// ShaderForm::gpuShader for gpu.
ShaderForm shaderFormOf(RenderForm resolved);

// Pixels of one row an invocation of the resolved form's render shader
// computes: 1 for shaped variants (render_shaped.comp) except those the runs
// form renders in runs (shapedRuns(): render_shaped_runs.comp), kGpuColumnsPerInvocation
// for the GPU form of lattice noise (render_gpu.comp), kColumnsPerInvocation
// otherwise (render.comp, and the shaders variants bring themselves, used in
// both forms: split/render.comp, simplex/render.comp; ownRenderTemplate()).
int columnsPerInvocation(const Variant& variant, RenderForm resolved);

// Whether the render shader pads each row to whole runs of
// kColumnsPerInvocation pixels (render.comp, split/render.comp and
// render_shaped_runs.comp, the last with the variant's channels per pixel).
bool padsRows(const Variant& variant, RenderForm resolved);

}  // namespace noisegen
