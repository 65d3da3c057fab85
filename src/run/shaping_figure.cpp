#include "run/shaping_figure.h"

#include "io/bitmap_font.h"
#include "run/preview.h"
#include "run/renderer.h"
#include "variant/registry.h"

namespace noisegen {
namespace {

constexpr int kMargin = 8;
constexpr int kTextScale = 2;
constexpr int kLabelHeight = io::kGlyphHeight * kTextScale + 2 * kMargin;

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

std::vector<ShapingPanel> shapingPanels() {
  return {
      {"noise", modified3(Fractal::none, 4, Pattern::none, 0, 0)},
      {"turbulence", modified3(Fractal::turbulence, 6, Pattern::none, 0, 0)},
      {"wood", modified3(Fractal::none, 4, Pattern::wood, 2.0, 0.5)},
      {"marble", modified3(Fractal::turbulence, 6, Pattern::marble, 0.75, 0.75)},
  };
}

Result<ColorFigure> renderShapingFigure(const vk::Context& context,
                                        const ComparisonOptions& options) {
  const std::vector<ShapingPanel> panels = shapingPanels();
  const int count = static_cast<int>(panels.size());
  ColorFigure figure;
  figure.width = kMargin + count * (options.panel + kMargin);
  figure.height = kLabelHeight + options.panel + kMargin;
  const auto pixelCount = std::size_t(figure.width) * std::size_t(figure.height);
  figure.pixels.assign(pixelCount * 3, -1.0f);  // black

  Plane plane;
  plane.width = options.panel;
  plane.height = options.panel;
  plane.origin = options.origin;
  plane.scale = options.scale;
  std::vector<float> labels(pixelCount, -1.0f);
  for (int index = 0; index < count; ++index) {
    const ShapingPanel& panel = panels[static_cast<std::size_t>(index)];
    auto renderer = Renderer::create(context, panel.variant);
    if (!renderer) return renderer.error();
    const int left = kMargin + index * (options.panel + kMargin);
    const int channels = previewChannels(panel.variant);
    NG_TRY(renderer->render(plane, [&](int y, int rows, std::span<const float> values) -> Status {
      const std::vector<float> preview = previewPixels(panel.variant, values);
      for (int row = 0; row < rows; ++row) {
        for (int i = 0; i < options.panel; ++i) {
          const std::size_t source =
              (std::size_t(row) * std::size_t(options.panel) + std::size_t(i)) *
              std::size_t(channels);
          const std::size_t target =
              (std::size_t(kLabelHeight + y + row) * std::size_t(figure.width) +
               std::size_t(left + i)) *
              3;
          for (std::size_t c = 0; c < 3; ++c)
            figure.pixels[target + c] = preview[source + (channels == 3 ? c : 0)];
        }
      }
      return okStatus();
    }));
    io::drawText(labels, figure.width, figure.height, left, kMargin, panel.label, kTextScale, 1.0f);
  }
  for (std::size_t i = 0; i < pixelCount; ++i) {
    if (labels[i] > 0.0f) {
      for (std::size_t c = 0; c < 3; ++c) figure.pixels[i * 3 + c] = 1.0f;
    }
  }
  return figure;
}

}  // namespace noisegen
