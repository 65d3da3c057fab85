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

}  // namespace

Result<Figure> renderComparison(const vk::Context& context, const ComparisonOptions& options) {
  const auto presetList = presets();
  const int count = static_cast<int>(presetList.size());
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
    const Preset& preset = presetList[static_cast<std::size_t>(index)];
    auto renderer = Renderer::create(context, variantFromPreset(preset, 3));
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
    io::drawText(figure.pixels, figure.width, figure.height, left, kMargin,
                 std::string(preset.name), kTextScale, kInk);
  }
  return figure;
}

}  // namespace noisegen
