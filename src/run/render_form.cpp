#include "run/render_form.h"

#include "gen/assembly.h"
#include "variant/registry.h"

namespace noisegen {

std::string_view renderFormName(RenderForm form) {
  switch (form) {
    case RenderForm::runs:
      return "runs";
    case RenderForm::gpu:
      return "gpu";
    case RenderForm::automatic:
      break;
  }
  return "auto";
}

std::optional<RenderForm> findRenderForm(std::string_view name) {
  for (RenderForm form : {RenderForm::automatic, RenderForm::runs, RenderForm::gpu}) {
    if (renderFormName(form) == name) return form;
  }
  return std::nullopt;
}

std::string joinedRenderFormNames() { return "auto, runs, gpu"; }

RenderForm resolveRenderForm(RenderForm requested, const vk::DeviceInfo& device) {
  if (requested != RenderForm::automatic) return requested;
  return device.type == "cpu" ? RenderForm::runs : RenderForm::gpu;
}

ShaderForm shaderFormOf(RenderForm resolved) {
  return resolved == RenderForm::gpu ? ShaderForm::gpuShader : ShaderForm::shader;
}

int columnsPerInvocation(const Variant& variant, RenderForm resolved) {
  if (isShaped(variant.shaping))
    return resolved == RenderForm::runs && shapedRuns(variant) ? kColumnsPerInvocation : 1;
  if (resolved == RenderForm::gpu && ownRenderTemplate(variant).empty())
    return kGpuColumnsPerInvocation;
  return kColumnsPerInvocation;
}

bool padsRows(const Variant& variant, RenderForm resolved) {
  if (isShaped(variant.shaping)) return resolved == RenderForm::runs && shapedRuns(variant);
  return resolved != RenderForm::gpu || !ownRenderTemplate(variant).empty();
}

}  // namespace noisegen
