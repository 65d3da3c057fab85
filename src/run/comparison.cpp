#include "run/comparison.h"

#include <string>

#include "run/panel_strip.h"
#include "variant/registry.h"

namespace noisegen {

namespace {

Variant presetVariant(std::string_view name) {
  return variantFromPreset(**findNamed(presets(), name, "preset", "preset"), 3);
}

}  // namespace

std::vector<StripPanel> comparisonPanels() {
  std::vector<StripPanel> panels;
  for (const Preset* preset : paperPresets()) {
    panels.push_back({std::string(preset->name), variantFromPreset(*preset, 3)});
  }
  return panels;
}

std::vector<StripPanel> familyPanels() {
  Variant value = presetVariant("modified");
  value.family = Family::value;
  value.gradient = kUnusedGradient;
  value.hash = Hash::mod289;
  return {{"gradient", presetVariant("modified")},
          {"value", value},
          {"simplex", presetVariant("simplex")},
          {"ashima", presetVariant("ashima")},
          {"cellular", presetVariant("worley")}};
}

}  // namespace noisegen
