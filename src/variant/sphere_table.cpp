#include "variant/sphere_table.h"

#include <cmath>
#include <cstdint>

namespace noisegen {
namespace {

// SplitMix64 (Steele, Lea & Flood 2014): small, exactly specified, identical
// on every platform, unlike libc's random().
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // Uniform in [-1, 1) with 53 random bits.
  double nextSigned() { return static_cast<double>(next() >> 11) * 0x1.0p-52 - 1.0; }

 private:
  std::uint64_t state_;
};

constexpr std::uint64_t kSeedBase = 0x6E6F69736567656Eull;  // "noisegen"

std::array<glm::vec4, kSphereTableSize> generate(int dim) {
  SplitMix64 rng(kSeedBase + static_cast<std::uint64_t>(dim));
  std::array<glm::vec4, kSphereTableSize> table{};
  for (auto& entry : table) {
    if (dim == 1) {
      entry.x = static_cast<float>(rng.nextSigned());
      continue;
    }
    // Rejection sampling inside the unit ball gives directions uniform on the
    // sphere; normalizing a cube sample (what noise.c did) would not.
    while (true) {
      double v[4] = {0, 0, 0, 0};
      double lengthSquared = 0;
      for (int i = 0; i < dim; ++i) {
        v[i] = rng.nextSigned();
        lengthSquared += v[i] * v[i];
      }
      if (lengthSquared > 1.0 || lengthSquared < 1e-6) continue;
      const double inverseLength = 1.0 / std::sqrt(lengthSquared);
      for (int i = 0; i < dim; ++i) entry[i] = static_cast<float>(v[i] * inverseLength);
      break;
    }
  }
  return table;
}

}  // namespace

const std::array<glm::vec4, kSphereTableSize>& sphereGradients(int dim) {
  static const std::array<std::array<glm::vec4, kSphereTableSize>, 4> tables{
      generate(1), generate(2), generate(3), generate(4)};
  return tables[static_cast<std::size_t>(dim - 1)];
}

}  // namespace noisegen
