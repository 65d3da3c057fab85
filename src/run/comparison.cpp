#include "run/comparison.h"

#include <string>

#include "run/panel_strip.h"
#include "variant/registry.h"

namespace noisegen {

std::vector<StripPanel> comparisonPanels() {
  std::vector<StripPanel> panels;
  for (const Preset& preset : presets()) {
    panels.push_back({std::string(preset.name), variantFromPreset(preset, 3)});
  }
  return panels;
}

}  // namespace noisegen
