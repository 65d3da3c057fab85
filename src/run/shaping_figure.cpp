#include "run/shaping_figure.h"

#include "variant/registry.h"

namespace noisegen {
namespace {

Variant modified3(Fractal fractal, int octaves, Pattern pattern, double frequency,
                  double strength) {
  Variant variant = variantFromPreset(**findNamed(presets(), "modified", "preset", "preset"), 3);
  variant.shaping.fractal = fractal;
  if (fractal != Fractal::none) variant.shaping.octaves = octaves;
  variant.shaping.pattern = pattern;
  variant.shaping.frequency = frequency;
  variant.shaping.strength = strength;
  return variant;
}

}  // namespace

std::vector<StripPanel> shapingPanels() {
  return {
      {"noise", modified3(Fractal::none, 4, Pattern::none, 0, 0)},
      {"turbulence", modified3(Fractal::turbulence, 6, Pattern::none, 0, 0)},
      {"wood", modified3(Fractal::none, 4, Pattern::wood, 2.0, 0.5)},
      {"marble", modified3(Fractal::turbulence, 6, Pattern::marble, 0.75, 0.75)},
  };
}

}  // namespace noisegen
