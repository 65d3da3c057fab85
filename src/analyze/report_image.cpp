#include "analyze/report_image.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "io/bitmap_font.h"

namespace noisegen::analyze {
namespace {

constexpr int kMargin = 12;
constexpr int kTextScale = 2;
constexpr int kLine = io::kGlyphHeight * kTextScale + 8;
constexpr int kPanelTop = kMargin + 2 * kLine;
constexpr float kBlack = -1.0f;
constexpr float kWhite = 1.0f;
constexpr float kGray = 0.0f;
constexpr double kDecades = 6.0;  // dynamic range of the log plots
// The spectra are drawn up to this frequency (or Nyquist, when lower): the
// noise's energy and the lattice harmonics 1, 2, 3 lie below it.
constexpr double kShownFrequency = 4.0;

double shownFrequency(const Analysis& a) { return std::min(kShownFrequency, 0.5 / a.sample.scale); }

class Canvas {
 public:
  explicit Canvas(ReportImage& image) : image_(image) {}
  void set(int x, int y, float value) {
    if (x < 0 || y < 0 || x >= image_.width || y >= image_.height) return;
    image_.pixels[std::size_t(y) * std::size_t(image_.width) + std::size_t(x)] = value;
  }
  void text(int x, int y, const std::string& s, float value = kWhite) {
    io::drawText(image_.pixels, image_.width, image_.height, x, y, s, kTextScale, value);
  }
  // A line from (x0, y0) to (x1, y1), one pixel wide.
  void line(int x0, int y0, int x1, int y1, float value) {
    const int steps = std::max({std::abs(x1 - x0), std::abs(y1 - y0), 1});
    for (int i = 0; i <= steps; ++i)
      set(x0 + (x1 - x0) * i / steps, y0 + (y1 - y0) * i / steps, value);
  }
  void frame(int left, int top, float value) {
    line(left, top, left + kReportPanel - 1, top, value);
    line(left, top + kReportPanel - 1, left + kReportPanel - 1, top + kReportPanel - 1, value);
    line(left, top, left, top + kReportPanel - 1, value);
    line(left + kReportPanel - 1, top, left + kReportPanel - 1, top + kReportPanel - 1, value);
  }

 private:
  ReportImage& image_;
};

std::string number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", value);
  return buffer;
}

std::string number(const std::optional<double>& value) { return value ? number(*value) : "-"; }

// The top-left panel x panel pixels of the slice, each sample one pixel
// (repeated when the slice is smaller), so the noise is seen at its scale.
void drawSlice(Canvas& c, const Analysis& a, int left, int top) {
  const int w = a.sample.width, h = a.sample.height;
  for (int y = 0; y < kReportPanel; ++y) {
    for (int x = 0; x < kReportPanel; ++x) {
      const int sx = x % w, sy = a.power.rowsOnly() ? 0 : y % h;
      const float v = a.firstSlice[std::size_t(sy) * std::size_t(w) + std::size_t(sx)];
      c.set(left + x, top + y, std::clamp(v, -1.0f, 1.0f));
    }
  }
}

// log10 of the averaged spectrum up to shownFrequency(), DC in the centre,
// each pixel the largest bin it covers (so narrow peaks stay visible), 6
// decades below the maximum.
void drawSpectrum(Canvas& c, const Analysis& a, int left, int top) {
  const PowerSpectrum& p = a.power;
  if (p.rowsOnly()) {
    c.text(left + kMargin, top + kReportPanel / 2, "1D: SEE THE RADIAL PLOT");
    return;
  }
  const int halfX = p.width() / 2, halfY = p.height() / 2;
  // Bins per panel pixel along each axis.
  const double stepX = 2 * shownFrequency(a) * p.width() * p.scale() / kReportPanel;
  const double stepY = 2 * shownFrequency(a) * p.height() * p.scale() / kReportPanel;
  const auto bin = [](int pixel, double step) {
    return int(std::floor((pixel - kReportPanel / 2) * step + 0.5));
  };
  std::vector<double> logs(std::size_t(kReportPanel) * kReportPanel, -INFINITY);
  double top10 = -INFINITY;
  for (int y = 0; y < kReportPanel; ++y) {
    const int ky0 = bin(y, stepY), ky1 = std::max(ky0 + 1, bin(y + 1, stepY));
    for (int x = 0; x < kReportPanel; ++x) {
      const int kx0 = bin(x, stepX), kx1 = std::max(kx0 + 1, bin(x + 1, stepX));
      double best = 0;
      for (int ky = std::max(ky0, -halfY); ky < std::min(ky1, halfY + 1); ++ky)
        for (int kx = std::max(kx0, -halfX); kx < std::min(kx1, halfX + 1); ++kx)
          if (kx != 0 || ky != 0) best = std::max(best, p.at(kx, ky));
      const double l = best > 0 ? std::log10(best) : -INFINITY;
      logs[std::size_t(y) * kReportPanel + std::size_t(x)] = l;
      top10 = std::max(top10, l);
    }
  }
  for (int y = 0; y < kReportPanel; ++y) {
    for (int x = 0; x < kReportPanel; ++x) {
      const double l = logs[std::size_t(y) * kReportPanel + std::size_t(x)];
      const double t = std::isfinite(l) ? std::clamp((l - top10) / kDecades + 1.0, 0.0, 1.0) : 0.0;
      c.set(left + x, top + y, float(2 * t - 1));
    }
  }
}

// log10 of the radial spectrum against frequency, 0 to shownFrequency(); the dashed
// line is the cutoff of the energy fraction.
void drawRadial(Canvas& c, const Analysis& a, int left, int top) {
  const auto& radial = a.spectrum.radial;
  c.frame(left, top, kGray);
  if (radial.empty()) return;
  double peak = 0;
  for (const RadialBin& bin : radial) peak = std::max(peak, bin.power);
  if (!(peak > 0)) return;
  const double shown = shownFrequency(a);
  const auto px = [&](double f) { return left + int(f / shown * (kReportPanel - 1)); };
  const auto py = [&](double power) {
    const double t = power > 0 ? std::clamp(std::log10(power / peak) / kDecades + 1, 0.0, 1.0) : 0;
    return top + kReportPanel - 1 - int(t * (kReportPanel - 1));
  };
  for (int y = 0; y < kReportPanel; y += 6)
    c.set(px(std::min(a.spectrum.cutoff, shown)), top + y, kGray);
  for (std::size_t i = 1; i < radial.size() && radial[i].frequency <= shown; ++i) {
    c.line(px(radial[i - 1].frequency), py(radial[i - 1].power), px(radial[i].frequency),
           py(radial[i].power), kWhite);
  }
}

// Counts per bin over [low, high), scaled to the tallest; gray lines at 0
// and at +-1.
void drawHistogram(Canvas& c, const Analysis& a, int left, int top) {
  const ValueStatistics& v = a.values;
  c.frame(left, top, kGray);
  const double low = v.histogramRange.low, high = v.histogramRange.high;
  const auto px = [&](double value) {
    return left + int((value - low) / (high - low) * (kReportPanel - 1));
  };
  for (double mark : {-1.0, 0.0, 1.0})
    if (mark > low && mark < high) c.line(px(mark), top, px(mark), top + kReportPanel - 1, kGray);
  const std::uint64_t tallest = *std::max_element(v.histogram.begin(), v.histogram.end());
  if (tallest == 0) return;
  const int bins = int(v.histogram.size());
  for (int b = 0; b < bins; ++b) {
    const int x0 = left + b * kReportPanel / bins, x1 = left + (b + 1) * kReportPanel / bins - 1;
    const int bar = int(double(v.histogram[std::size_t(b)]) / double(tallest) * (kReportPanel - 2));
    for (int x = x0; x <= std::max(x0, x1 - 1); ++x)
      c.line(x, top + kReportPanel - 1, x, top + kReportPanel - 1 - bar, kWhite);
  }
}

}  // namespace

ReportImage reportImage(const Analysis& a) {
  ReportImage image;
  image.width = kMargin + 4 * (kReportPanel + kMargin);
  image.height = kPanelTop + kReportPanel + kMargin + 2 * kLine;
  image.pixels.assign(std::size_t(image.width) * std::size_t(image.height), kBlack);
  Canvas c(image);
  c.text(kMargin, kMargin, a.variant + "  (" + a.device + ")");
  const SpectrumSummary& s = a.spectrum;
  std::string numbers = "PEAK F " + number(s.peakFrequency) + "  ABOVE F " + number(s.cutoff) +
                        ": " + number(s.fractionAboveCutoff) + "  ANISOTROPY " +
                        number(s.anisotropy) + "  VARIANCE " + number(a.values.variance) +
                        "  PERIOD " + number(a.periodX.period) + "  SEEDS R " +
                        (a.seedCorrelation.defined ? number(a.seedCorrelation.value) : "-");
  c.text(kMargin, kMargin + kLine, numbers, kGray + 0.6f);
  const int captionY = kPanelTop + kReportPanel + 8;
  const auto left = [](int panel) { return kMargin + panel * (kReportPanel + kMargin); };
  drawSlice(c, a, left(0), kPanelTop);
  drawSpectrum(c, a, left(1), kPanelTop);
  drawRadial(c, a, left(2), kPanelTop);
  drawHistogram(c, a, left(3), kPanelTop);
  c.text(left(0), captionY, "SLICE (" + number(kReportPanel * a.sample.scale) + " UNITS)");
  c.text(left(1), captionY,
         "LOG POWER, F -" + number(shownFrequency(a)) + " TO +" + number(shownFrequency(a)));
  c.text(left(2), captionY, "RADIAL POWER (LOG), F 0 TO " + number(shownFrequency(a)));
  c.text(left(3), captionY,
         "HISTOGRAM " + number(a.values.histogramRange.low) + " TO " +
             number(a.values.histogramRange.high));
  return image;
}

}  // namespace noisegen::analyze
