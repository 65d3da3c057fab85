#include "analyze/fft.h"

#include <fftw3.h>

#include <complex>
#include <cstring>
#include <memory>

namespace noisegen::analyze {
namespace {

struct FftwFree {
  void operator()(void* p) const { fftw_free(p); }
};
struct PlanDestroy {
  void operator()(fftw_plan_s* plan) const { fftw_destroy_plan(plan); }
};
using RealBuffer = std::unique_ptr<double[], FftwFree>;
using ComplexBuffer = std::unique_ptr<fftw_complex[], FftwFree>;
using Plan = std::unique_ptr<fftw_plan_s, PlanDestroy>;

RealBuffer realBuffer(std::size_t count) {
  return RealBuffer(static_cast<double*>(fftw_malloc(count * sizeof(double))));
}
ComplexBuffer complexBuffer(std::size_t count) {
  return ComplexBuffer(static_cast<fftw_complex*>(fftw_malloc(count * sizeof(fftw_complex))));
}

double norm(const fftw_complex& c) { return c[0] * c[0] + c[1] * c[1]; }

}  // namespace

std::vector<double> periodogram2d(std::span<const double> image, int width, int height) {
  const std::size_t half = static_cast<std::size_t>(width / 2 + 1);
  const std::size_t count = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  RealBuffer in = realBuffer(count);
  ComplexBuffer out = complexBuffer(half * static_cast<std::size_t>(height));
  // FFTW's row-major n0 x n1 is height x width.
  Plan plan(fftw_plan_dft_r2c_2d(height, width, in.get(), out.get(), FFTW_ESTIMATE));
  std::memcpy(in.get(), image.data(), count * sizeof(double));
  fftw_execute(plan.get());
  std::vector<double> power(half * static_cast<std::size_t>(height));
  for (std::size_t i = 0; i < power.size(); ++i) power[i] = norm(out[i]);
  return power;
}

std::vector<double> periodogramRows(std::span<const double> image, int width, int height) {
  const std::size_t half = static_cast<std::size_t>(width / 2 + 1);
  RealBuffer in = realBuffer(static_cast<std::size_t>(width));
  ComplexBuffer out = complexBuffer(half);
  Plan plan(fftw_plan_dft_r2c_1d(width, in.get(), out.get(), FFTW_ESTIMATE));
  std::vector<double> power(half, 0.0);
  for (int row = 0; row < height; ++row) {
    std::memcpy(in.get(), image.data() + static_cast<std::size_t>(row) * std::size_t(width),
                static_cast<std::size_t>(width) * sizeof(double));
    fftw_execute(plan.get());
    for (std::size_t k = 0; k < half; ++k) power[k] += norm(out[k]);
  }
  return power;
}

std::vector<double> autocorrelation(std::span<const double> x) {
  // Zero padding to at least 2n makes the circular correlation linear.
  const int padded = static_cast<int>(2 * x.size());
  const std::size_t half = static_cast<std::size_t>(padded / 2 + 1);
  RealBuffer in = realBuffer(static_cast<std::size_t>(padded));
  ComplexBuffer spectrum = complexBuffer(half);
  Plan forward(fftw_plan_dft_r2c_1d(padded, in.get(), spectrum.get(), FFTW_ESTIMATE));
  Plan backward(fftw_plan_dft_c2r_1d(padded, spectrum.get(), in.get(), FFTW_ESTIMATE));
  std::memset(in.get(), 0, static_cast<std::size_t>(padded) * sizeof(double));
  std::memcpy(in.get(), x.data(), x.size() * sizeof(double));
  fftw_execute(forward.get());
  for (std::size_t k = 0; k < half; ++k) {
    spectrum[k][0] = norm(spectrum[k]);
    spectrum[k][1] = 0.0;
  }
  fftw_execute(backward.get());  // unnormalized: scale by 1 / padded
  std::vector<double> r(x.size());
  for (std::size_t lag = 0; lag < x.size(); ++lag) r[lag] = in[lag] / padded;
  return r;
}

}  // namespace noisegen::analyze
