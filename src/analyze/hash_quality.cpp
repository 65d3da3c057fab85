#include "analyze/hash_quality.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include "ref/reference.h"
#include "variant/registry.h"

namespace noisegen::analyze {
namespace {

constexpr std::uint64_t kMaxBoxCells = std::uint64_t{1} << 25;
constexpr int kAvalancheBits = 16;

// SplitMix64: a fixed, documented generator, so the avalanche cells are the
// same on every run.
std::uint64_t splitMix(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

std::uint64_t power(int base, int exponent) {
  std::uint64_t out = 1;
  for (int i = 0; i < exponent; ++i) out *= std::uint64_t(base);
  return out;
}

// One period per axis when that box is small enough, else a cube of
// 2^boxBits cells or a little fewer (sides a power of two).
int boxSide(Hash hash, int dim, int boxBits) {
  const int period = info(hash).period;
  if (period > 0 && power(period, dim) <= kMaxBoxCells) return period;
  return 1 << (boxBits / dim);
}

// The gradient's signs as a number, x most significant: for every hash but
// perm that is top(v, dim), the digits the corner gradient reads.
int cornerIndex(const Variant& corner, std::uint32_t v) {
  const glm::dvec4 g = ref::gradient(corner, v);
  int index = 0;
  for (int i = 0; i < corner.dim; ++i) index = (index << 1) | (g[i] < 0 ? 1 : 0);
  return index;
}

void measureBox(const Variant& variant, HashQuality& out) {
  const int side = out.boxSide;
  std::vector<std::uint32_t> values;
  values.reserve(out.cells);
  std::vector<std::uint64_t> ones(std::size_t(out.digits), 0);
  glm::ivec4 cell{0};
  for (std::uint64_t n = 0; n < out.cells; ++n) {
    std::uint64_t rest = n;
    for (int axis = 0; axis < variant.dim; ++axis) {
      cell[axis] = int(rest % std::uint64_t(side));
      rest /= std::uint64_t(side);
    }
    const std::uint32_t v = ref::hash(variant, cell);
    values.push_back(v);
    const std::uint32_t digits = leadingDigits(variant.hash, v, out.digits);
    for (int d = 0; d < out.digits; ++d)
      ones[std::size_t(d)] += (digits >> (out.digits - 1 - d)) & 1u;
    ++out.cornerUse[std::size_t(cornerIndex(variant, v))];
    if (n < std::uint64_t(side)) ++out.cornerUseRow[std::size_t(cornerIndex(variant, v))];
  }
  for (int d = 0; d < out.digits; ++d) {
    const double p = double(ones[std::size_t(d)]) / double(out.cells);
    out.digitOnes.push_back(p);
    out.maxDigitBias = std::max(out.maxDigitBias, std::abs(p - 0.5));
  }
  std::sort(values.begin(), values.end());
  out.distinct = std::uint64_t(std::unique(values.begin(), values.end()) - values.begin());
}

void measureAvalanche(const Variant& variant, int samples, HashQuality& out) {
  const int inputs = variant.dim * kAvalancheBits;
  std::vector<std::uint64_t> changes(std::size_t(inputs * out.digits), 0);
  std::uint64_t state = 0x616E616C797A65ull;  // "analyze"
  for (int s = 0; s < samples; ++s) {
    glm::ivec4 cell{0};
    for (int axis = 0; axis < variant.dim; ++axis)
      cell[axis] = int(splitMix(state) % 65536) - 32768;
    const std::uint32_t base = leadingDigits(variant.hash, ref::hash(variant, cell), out.digits);
    for (int input = 0; input < inputs; ++input) {
      glm::ivec4 flipped = cell;
      flipped[input / kAvalancheBits] ^= 1 << (input % kAvalancheBits);
      const std::uint32_t other =
          leadingDigits(variant.hash, ref::hash(variant, flipped), out.digits);
      const std::uint32_t changed = base ^ other;
      for (int d = 0; d < out.digits; ++d)
        changes[std::size_t(input * out.digits + d)] += (changed >> (out.digits - 1 - d)) & 1u;
    }
  }
  double sum = 0;
  for (std::uint64_t count : changes) {
    const double p = double(count) / samples;
    sum += p;
    out.maxAvalancheBias = std::max(out.maxAvalancheBias, std::abs(p - 0.5));
  }
  out.avalanche = sum / double(changes.size());
}

}  // namespace

int hashDigits(Hash hash) {
  const std::uint64_t range = info(hash).range;
  return std::min(32, int(std::bit_width(range)) - 1);
}

std::uint32_t leadingDigits(Hash hash, std::uint32_t v, int digits) {
  if (hash == Hash::perm) return v & std::uint32_t((std::uint64_t{1} << digits) - 1);
  return std::uint32_t((std::uint64_t{v} << digits) / info(hash).range);
}

HashQuality hashQuality(Hash hash, const HashQualityOptions& options) {
  Variant variant;
  variant.dim = options.dim;
  variant.gradient = Gradient::corner;
  variant.hash = hash;
  variant.seed = options.seed;
  HashQuality out;
  out.hash = std::string(info(hash).name);
  out.dim = options.dim;
  out.range = info(hash).range;
  out.digits = hashDigits(hash);
  out.boxSide = boxSide(hash, options.dim, options.boxBits);
  out.cells = power(out.boxSide, options.dim);
  out.cornerUse.assign(std::size_t(1) << options.dim, 0);
  out.cornerUseRow.assign(std::size_t(1) << options.dim, 0);
  measureBox(variant, out);
  measureAvalanche(variant, options.avalancheSamples, out);
  return out;
}

}  // namespace noisegen::analyze
