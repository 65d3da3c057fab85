// The FFTs the analysis needs, over FFTW3 (real to complex, double). Plans
// are made with FFTW_ESTIMATE: FFTW_MEASURE times candidate algorithms and
// may pick another one from run to run, which would change the last bits of
// the spectra; ESTIMATE keeps the analysis deterministic.
#pragma once

#include <span>
#include <vector>

namespace noisegen::analyze {

// |F(kx, ky)|^2 of a width x height real image, the half spectrum FFTW
// returns: kx in [0, width / 2], ky in [0, height), stored at
// ky * (width / 2 + 1) + kx.
std::vector<double> periodogram2d(std::span<const double> image, int width, int height);

// |F(k)|^2 of each row of a width x height image, summed over the rows:
// width / 2 + 1 values.
std::vector<double> periodogramRows(std::span<const double> image, int width, int height);

// Linear (not circular) autocorrelation sums r(L) = sum_i x_i x_{i+L} for
// L in [0, x.size()), through a zero-padded FFT.
std::vector<double> autocorrelation(std::span<const double> x);

}  // namespace noisegen::analyze
