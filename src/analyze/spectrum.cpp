#include "analyze/spectrum.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "analyze/fft.h"

namespace noisegen::analyze {
namespace {

constexpr int kHarmonics = 3;
// A lattice peak is the bins within 1 of the axis point against the axis
// bins kPeakGap to kPeakSides away (the Hann window spreads a line over +-1).
constexpr int kPeakGap = 3;
constexpr int kPeakSides = 8;

std::vector<double> hann(int n) {
  std::vector<double> w(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    w[std::size_t(i)] = 0.5 - 0.5 * std::cos(2 * std::numbers::pi * i / n);
  return w;
}

// Visits every bin of the full spectrum once per conjugate pair, with the
// weight (1 or 2) of the bins it stands for, as signed (kx, ky) with kx >= 0.
template <typename Visit>
void forEachBin(const PowerSpectrum& s, Visit visit) {
  const int half = s.width() / 2;
  const int rows = s.rowsOnly() ? 1 : s.height();
  for (int row = 0; row < rows; ++row) {
    const int ky = row <= s.height() / 2 ? row : row - s.height();
    for (int kx = 0; kx <= half; ++kx) {
      if (kx == 0 && ky == 0) continue;  // DC: the mean, removed
      const bool selfConjugate = kx == 0 || (s.width() % 2 == 0 && kx == half);
      visit(kx, s.rowsOnly() ? 0 : ky, selfConjugate ? 1.0 : 2.0);
    }
  }
}

double radiusOf(const PowerSpectrum& s, int kx, int ky) {
  return std::hypot(s.frequencyX(kx), s.rowsOnly() ? 0.0 : s.frequencyY(ky));
}

std::optional<double> ratio(double numerator, double denominator) {
  if (!(denominator > 0)) return std::nullopt;
  return numerator / denominator;
}

std::vector<RadialBin> radialSpectrum(const PowerSpectrum& s) {
  const double ring = s.ringWidth();
  const double nyquist = 0.5 / s.scale();
  const int rings = static_cast<int>(std::floor(nyquist / ring + 1e-9));
  std::vector<double> sum(std::size_t(rings) + 1, 0.0), weight(std::size_t(rings) + 1, 0.0);
  forEachBin(s, [&](int kx, int ky, double w) {
    const long index = std::lround(radiusOf(s, kx, ky) / ring);
    if (index < 1 || index > rings) return;
    sum[std::size_t(index)] += w * s.at(kx, ky);
    weight[std::size_t(index)] += w;
  });
  std::vector<RadialBin> out;
  for (int r = 1; r <= rings; ++r) {
    if (weight[std::size_t(r)] == 0) continue;
    out.push_back({r * ring, sum[std::size_t(r)] / weight[std::size_t(r)], sum[std::size_t(r)]});
  }
  return out;
}

// The octave [f_i, 2 f_i) over every ring i as its lower edge, by energy.
void bestOctave(const std::vector<RadialBin>& radial, SpectrumSummary& out) {
  double total = 0;
  for (const RadialBin& bin : radial) total += bin.energy;
  if (!(total > 0)) return;
  double best = -1;
  std::size_t end = 0;
  double inside = 0;
  for (std::size_t i = 0; i < radial.size(); ++i) {
    while (end < radial.size() && radial[end].frequency < 2 * radial[i].frequency)
      inside += radial[end++].energy;
    if (inside > best) {
      best = inside;
      out.octaveLow = radial[i].frequency;
    }
    inside -= radial[i].energy;
  }
  out.octaveFraction = best / total;
}

double peakFrequency(const std::vector<RadialBin>& radial) {
  const std::ptrdiff_t n = std::ssize(radial);
  double best = -1;
  double frequency = radial.front().frequency;
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    double smoothed = 0;
    for (std::ptrdiff_t j = std::max<std::ptrdiff_t>(0, i - 2); j <= std::min(n - 1, i + 2); ++j)
      smoothed += radial[std::size_t(j)].energy;
    if (smoothed > best) {
      best = smoothed;
      frequency = radial[std::size_t(i)].frequency;
    }
  }
  return frequency;
}

std::optional<double> anisotropy(const PowerSpectrum& s) {
  if (s.rowsOnly()) return std::nullopt;
  const double nyquist = 0.5 / s.scale();
  double axis = 0, axisWeight = 0, diagonal = 0, diagonalWeight = 0;
  const double border = std::tan(std::numbers::pi / 8);  // 22.5 degrees
  forEachBin(s, [&](int kx, int ky, double w) {
    const double fx = std::abs(s.frequencyX(kx)), fy = std::abs(s.frequencyY(ky));
    if (std::hypot(fx, fy) > nyquist) return;
    const bool nearAxis = std::min(fx, fy) < border * std::max(fx, fy);
    (nearAxis ? axis : diagonal) += w * s.at(kx, ky);
    (nearAxis ? axisWeight : diagonalWeight) += w;
  });
  if (axisWeight == 0 || diagonalWeight == 0) return std::nullopt;
  return ratio(axis / axisWeight, diagonal / diagonalWeight);
}

// Distance along the axis, in bins, from the axis point (+-K, 0) or
// (0, +-K) of a bin within one bin of that axis; -1 for other bins.
int alongAxis(const PowerSpectrum& s, int kx, int ky, int binsX, int binsY) {
  if (s.rowsOnly()) return std::abs(kx - binsX);
  if (std::abs(ky) <= 1) return std::abs(kx - binsX);
  if (kx <= 1) return std::abs(std::abs(ky) - binsY);
  return -1;
}

// The axis points of harmonic k against the same axes a few bins to either
// side: a line in the spectrum, not the ridge that the fade's cell-face
// derivatives put along both axes at every frequency.
std::vector<LatticePeak> latticePeaks(const PowerSpectrum& s) {
  std::vector<LatticePeak> out;
  for (int k = 1; k <= kHarmonics; ++k) {
    const int binsX = static_cast<int>(std::lround(k * s.width() * s.scale()));
    const int binsY = static_cast<int>(std::lround(k * s.height() * s.scale()));
    // Room for the side bins below Nyquist.
    const int margin = kPeakSides + 1;
    if (binsX + margin > s.width() / 2 || (!s.rowsOnly() && binsY + margin > s.height() / 2)) break;
    if (binsX - margin < 1 || (!s.rowsOnly() && binsY - margin < 1)) continue;
    double peak = 0, peakWeight = 0, side = 0, sideWeight = 0;
    forEachBin(s, [&](int kx, int ky, double w) {
      const int d = alongAxis(s, kx, ky, binsX, binsY);
      if (d < 0 || d > kPeakSides) return;
      if (d <= 1) {
        peak += w * s.at(kx, ky);
        peakWeight += w;
      } else if (d >= kPeakGap) {
        side += w * s.at(kx, ky);
        sideWeight += w;
      }
    });
    LatticePeak entry{k, double(k), std::nullopt};
    if (peakWeight > 0 && sideWeight > 0) entry.ratio = ratio(peak / peakWeight, side / sideWeight);
    out.push_back(entry);
  }
  return out;
}

}  // namespace

PowerSpectrum::PowerSpectrum(int width, int height, double scale, bool rowsOnly)
    : width_(width),
      height_(height),
      scale_(scale),
      rowsOnly_(rowsOnly),
      power_(std::size_t(width / 2 + 1) * std::size_t(rowsOnly ? 1 : height), 0.0) {}

double PowerSpectrum::ringWidth() const {
  if (rowsOnly_) return 1.0 / (width_ * scale_);
  return 1.0 / (std::min(width_, height_) * scale_);
}

Status PowerSpectrum::add(const Field& field) {
  if (field.width != width_ || field.height != height_ || field.scale != scale_ ||
      field.rowsOnly != rowsOnly_ ||
      field.values.size() != std::size_t(width_) * std::size_t(height_)) {
    return usageError("spectrum: every field must be " + std::to_string(width_) + "x" +
                      std::to_string(height_) + " at the same scale");
  }
  double mean = 0;
  for (float v : field.values) mean += v;
  mean /= static_cast<double>(field.values.size());
  const std::vector<double> wx = hann(width_);
  const std::vector<double> wy =
      rowsOnly_ ? std::vector<double>(std::size_t(height_), 1.0) : hann(height_);
  std::vector<double> image(field.values.size());
  double windowSquares = 0;
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      const double w = wx[std::size_t(x)] * wy[std::size_t(y)];
      const std::size_t i = std::size_t(y) * std::size_t(width_) + std::size_t(x);
      image[i] = (field.values[i] - mean) * w;
      windowSquares += w * w;
    }
  }
  const std::vector<double> power =
      rowsOnly_ ? periodogramRows(image, width_, height_) : periodogram2d(image, width_, height_);
  const double pixels = rowsOnly_ ? double(width_) : double(width_) * double(height_);
  // For rowsOnly the rows' periodograms were summed: windowSquares covers
  // every row, pixels one row, so the rows are averaged.
  const double norm = pixels * windowSquares;
  for (std::size_t i = 0; i < power_.size(); ++i) {
    power_[i] = (power_[i] * fields_ + power[i] / norm) / (fields_ + 1);
  }
  ++fields_;
  return okStatus();
}

double PowerSpectrum::at(int kx, int ky) const {
  if (kx < 0) {  // conjugate symmetry of a real field's spectrum
    kx = -kx;
    ky = -ky;
  }
  if (rowsOnly_) return power_[std::size_t(kx)];
  const int row = ky < 0 ? ky + height_ : ky;
  return power_[std::size_t(row) * std::size_t(width_ / 2 + 1) + std::size_t(kx)];
}

SpectrumSummary summarize(const PowerSpectrum& s, double cutoff) {
  SpectrumSummary out;
  out.cutoff = cutoff;
  double above = 0;
  forEachBin(s, [&](int kx, int ky, double w) {
    const double p = w * s.at(kx, ky);
    out.totalPower += p;
    if (radiusOf(s, kx, ky) > cutoff) above += p;
  });
  out.fractionAboveCutoff = ratio(above, out.totalPower);
  out.radial = radialSpectrum(s);
  if (out.totalPower > 0 && !out.radial.empty()) {
    out.peakFrequency = peakFrequency(out.radial);
    bestOctave(out.radial, out);
    double below = 0, total = 0;
    for (const RadialBin& bin : out.radial) total += bin.energy;
    for (const RadialBin& bin : out.radial) {
      below += bin.energy;
      if (below >= 0.5 * total) {
        out.medianFrequency = bin.frequency;
        break;
      }
    }
  }
  if (out.totalPower > 0) {
    out.anisotropy = anisotropy(s);
    out.latticePeaks = latticePeaks(s);
  }
  return out;
}

}  // namespace noisegen::analyze
