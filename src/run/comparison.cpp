#include "run/comparison.h"

#include <string>

#include "io/bitmap_font.h"
#include "run/renderer.h"
#include "variant/registry.h"

namespace noisegen {
namespace {

constexpr int kMargin = 8;
constexpr int kTextScale = 2;
constexpr int kLabelHeight = io::kGlyphHeight * kTextScale + 2 * kMargin;
constexpr float kBackground = -1.0f;  // black in PNG
constexpr float kInk = 1.0f;          // white

Variant presetVariant(std::string_view name) {
  return variantFromPreset(**findNamed(presets(), name, "preset", "preset"), 3);
}

}  // namespace

std::vector<ComparisonPanel> paperPanels() {
  std::vector<ComparisonPanel> out;
  for (const Preset* preset : paperPresets()) {
    out.push_back({std::string(preset->name), variantFromPreset(*preset, 3)});
  }
  return out;
}

std::vector<ComparisonPanel> familyPanels() {
  Variant value = presetVariant("modified");
  value.family = Family::value;
  value.gradient = kUnusedGradient;
  value.hash = Hash::mod289;
  return {{"gradient", presetVariant("modified")},
          {"value", value},
          {"simplex", presetVariant("simplex")},
          {"ashima", presetVariant("ashima")}};
}

Result<Figure> renderComparison(const vk::Context& context, const ComparisonOptions& options) {
  const std::vector<ComparisonPanel> panels =
      options.panels.empty() ? paperPanels() : options.panels;
  const int count = static_cast<int>(panels.size());
  Figure figure;
  figure.width = kMargin + count * (options.panel + kMargin);
  figure.height = kLabelHeight + options.panel + kMargin;
  figure.pixels.assign(std::size_t(figure.width) * std::size_t(figure.height), kBackground);

  Plane plane;
  plane.width = options.panel;
  plane.height = options.panel;
  plane.origin = options.origin;
  plane.scale = options.scale;
  for (int index = 0; index < count; ++index) {
    const ComparisonPanel& panel = panels[static_cast<std::size_t>(index)];
    auto renderer = Renderer::create(context, panel.variant);
    if (!renderer) return renderer.error();
    const int left = kMargin + index * (options.panel + kMargin);
    NG_TRY(renderer->render(plane, [&](int y, int rows, std::span<const float> values) -> Status {
      for (int row = 0; row < rows; ++row) {
        const std::size_t target =
            std::size_t(kLabelHeight + y + row) * std::size_t(figure.width) + std::size_t(left);
        std::copy_n(values.begin() + std::ptrdiff_t(row) * options.panel, options.panel,
                    figure.pixels.begin() + std::ptrdiff_t(target));
      }
      return okStatus();
    }));
    io::drawText(figure.pixels, figure.width, figure.height, left, kMargin, panel.label, kTextScale,
                 kInk);
  }
  return figure;
}

}  // namespace noisegen
