// The power spectrum of sampled fields and what it says about the noise:
// the radially averaged spectrum, its peak, the energy above a frequency
// (band-limitedness), anisotropy and peaks at the lattice frequency.
// Definitions: docs/quality.md.
#pragma once

#include <optional>
#include <vector>

#include "analyze/field.h"
#include "util/result.h"

namespace noisegen::analyze {

// Windowed periodograms of equally sized fields, averaged: each field's mean
// is removed and it is multiplied by a separable Hann window (the noise does
// not wrap at the image border, and without a window the border would leak
// energy along the axes), then P = |F|^2 / (pixels * sum of window^2), so the
// bins of one field sum to about its variance.
class PowerSpectrum {
 public:
  PowerSpectrum(int width, int height, double scale, bool rowsOnly);

  // The field must have the size, scale and rowsOnly given at construction.
  Status add(const Field& field);

  int width() const { return width_; }
  int height() const { return height_; }
  double scale() const { return scale_; }
  bool rowsOnly() const { return rowsOnly_; }
  int fields() const { return fields_; }
  // Averaged power at the signed bin (kx, ky), |kx| <= width / 2,
  // |ky| <= height / 2 (ky ignored for rowsOnly).
  double at(int kx, int ky) const;
  // Frequency of a bin, in cycles per lattice unit.
  double frequencyX(int kx) const { return kx / (width_ * scale_); }
  double frequencyY(int ky) const { return ky / (height_ * scale_); }
  // Spacing of the radial rings: the coarser of the two axes' bin spacings.
  double ringWidth() const;

 private:
  int width_;
  int height_;
  double scale_;
  bool rowsOnly_;
  int fields_ = 0;
  std::vector<double> power_;  // half spectrum (width / 2 + 1) x height, or x 1 for rowsOnly
};

struct RadialBin {
  double frequency = 0;  // ring centre, cycles per lattice unit
  double power = 0;      // mean power per bin in the ring
  double energy = 0;     // the ring's total: power times its number of bins
};

// Mean power within one bin of the axis points (+-k, 0), (0, +-k) of the
// lattice frequency k (cycles per lattice unit) over that of the same axes
// 3 to 8 bins to either side: 1 means no line at the lattice frequency.
struct LatticePeak {
  int harmonic = 1;
  double frequency = 0;
  std::optional<double> ratio;
};

struct SpectrumSummary {
  std::vector<RadialBin> radial;  // rings 1 .. the Nyquist frequency
  double totalPower = 0;          // sum over every bin but DC: about the variance
  // The ring that carries the most energy (ring energies smoothed over 5
  // rings, since rings near DC hold few bins), and the frequency below which
  // half of the energy lies.
  std::optional<double> peakFrequency;
  std::optional<double> medianFrequency;
  // The octave [f, 2f) that holds the largest share of the energy inside
  // the Nyquist circle, and that share: the slides' "most energy in one
  // octave", measured.
  std::optional<double> octaveLow;
  std::optional<double> octaveFraction;
  double cutoff = 1.0;
  std::optional<double> fractionAboveCutoff;
  // Mean power per bin within 22.5 degrees of the axes over that within
  // 22.5 degrees of the diagonals, inside the Nyquist circle; 1 is
  // isotropic, above 1 axis-aligned. Not defined for 1D (rowsOnly).
  std::optional<double> anisotropy;
  std::vector<LatticePeak> latticePeaks;  // harmonics 1, 2, 3 below Nyquist
};

SpectrumSummary summarize(const PowerSpectrum& spectrum, double cutoff);

}  // namespace noisegen::analyze
