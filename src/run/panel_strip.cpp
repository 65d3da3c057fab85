#include "run/panel_strip.h"

#include <algorithm>
#include <cstddef>

#include "io/bitmap_font.h"
#include "run/preview.h"

namespace noisegen {
namespace {

constexpr int kMargin = 8;
constexpr int kTextScale = 2;
constexpr int kLabelHeight = io::kGlyphHeight * kTextScale + 2 * kMargin;
constexpr float kBackground = -1.0f;  // black
constexpr float kInk = 1.0f;          // white

bool displaysDistance(const Variant& variant) {
  return variant.family == Family::cellular && variant.cellular.feature != Feature::cell;
}

// Copies `rows` rendered rows of one panel into the figure's band, from
// band row `firstRow`, at column `left`.
void placePanel(std::span<const float> values, const StripPanel& panel, int side, int firstRow,
                int rows, int channels, int figureWidth, int left, std::vector<float>& band) {
  std::vector<float> preview = channels == 1 ? std::vector<float>(values.begin(), values.end())
                                             : previewPixels(panel.variant, values);
  // Cellular distances lie in [0, about 1]: shown as 2 F - 1, so that they
  // span the figure's black..white as the other families' [-1, 1] do.
  if (channels == 1 && displaysDistance(panel.variant)) {
    for (float& v : preview) v = 2.0f * v - 1.0f;
  }
  const int sourceChannels = channels == 1 ? 1 : previewChannels(panel.variant);
  for (int row = 0; row < rows; ++row) {
    for (int i = 0; i < side; ++i) {
      const std::size_t source =
          (std::size_t(row) * std::size_t(side) + std::size_t(i)) * std::size_t(sourceChannels);
      const std::size_t target =
          (std::size_t(firstRow + row) * std::size_t(figureWidth) + std::size_t(left + i)) *
          std::size_t(channels);
      for (int c = 0; c < channels; ++c) {
        band[target + std::size_t(c)] = preview[source + std::size_t(sourceChannels == 1 ? 0 : c)];
      }
    }
  }
}

// Background rows [0, rows) with the labels drawn in white.
std::vector<float> labelRows(const std::vector<StripPanel>& panels, int side, int width,
                             int channels) {
  std::vector<float> ink(std::size_t(width) * std::size_t(kLabelHeight), kBackground);
  for (std::size_t index = 0; index < panels.size(); ++index) {
    const int left = kMargin + int(index) * (side + kMargin);
    io::drawText(ink, width, kLabelHeight, left, kMargin, panels[index].label, kTextScale, kInk);
  }
  std::vector<float> rows(ink.size() * std::size_t(channels));
  for (std::size_t i = 0; i < ink.size(); ++i) {
    std::fill_n(rows.begin() + std::ptrdiff_t(i) * channels, channels, ink[i]);
  }
  return rows;
}

}  // namespace

StripSize stripSize(int panelCount, int panelSide) {
  return {kMargin + panelCount * (panelSide + kMargin), kLabelHeight + panelSide + kMargin};
}

Status renderStrip(const vk::Context& context, const ComparisonOptions& options,
                   const std::vector<StripPanel>& panels, int channels, const BandSink& sink,
                   std::size_t bandFloats) {
  const int side = options.panel;
  const StripSize size = stripSize(int(panels.size()), side);
  // Every pipeline first: a bad variant fails before any row is written.
  std::vector<Renderer> renderers;
  for (const StripPanel& panel : panels) {
    auto renderer = Renderer::create(context, panel.variant);
    if (!renderer) return renderer.error();
    renderers.push_back(std::move(*renderer));
  }
  const std::vector<float> labels = labelRows(panels, side, size.width, channels);
  NG_TRY(sink(0, kLabelHeight, labels));

  const std::size_t rowFloats = std::size_t(size.width) * std::size_t(channels);
  const int bandRows = int(std::clamp<std::size_t>(bandFloats / rowFloats, 1, std::size_t(side)));
  std::vector<float> band;
  for (int y = 0; y < side; y += bandRows) {
    const int rows = std::min(bandRows, side - y);
    band.assign(rowFloats * std::size_t(rows), kBackground);
    // The band is a region of each panel's plane: the same arithmetic as
    // rendering the panel whole (Plane::regionY).
    Plane plane;
    plane.width = side;
    plane.height = rows;
    plane.origin = options.origin;
    plane.scale = options.scale;
    plane.regionY = y;
    for (std::size_t index = 0; index < panels.size(); ++index) {
      const int left = kMargin + int(index) * (side + kMargin);
      NG_TRY(renderers[index].render(
          plane, [&](int panelY, int panelRows, std::span<const float> values) -> Status {
            placePanel(values, panels[index], side, panelY, panelRows, channels, size.width, left,
                       band);
            return okStatus();
          }));
    }
    NG_TRY(sink(kLabelHeight + y, rows, band));
  }
  const std::vector<float> bottom(rowFloats * std::size_t(kMargin), kBackground);
  return sink(kLabelHeight + side, kMargin, bottom);
}

}  // namespace noisegen
