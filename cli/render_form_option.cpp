#include "cli/render_form_option.h"

namespace noisegen::cli {

void addRenderFormOption(CLI::App& command, std::string& value) {
  command
      .add_option("--render-form", value,
                  "Render shader: runs (16 pixels per invocation, for CPU devices), gpu (one "
                  "pixel per invocation, for GPUs) or auto (by the device's type)")
      ->capture_default_str();
}

Result<RenderForm> resolveRenderFormOption(const std::string& value) {
  const auto form = findRenderForm(value);
  if (!form) {
    return usageError("--render-form '" + value +
                      "': unknown render form (allowed: " + joinedRenderFormNames() + ")");
  }
  return *form;
}

}  // namespace noisegen::cli
