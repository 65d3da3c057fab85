// The project's own measures of a lattice hash (docs/quality.md "Hashes"):
// distinct values, the bias of each output digit, avalanche, and how evenly
// the corner gradients are used. The hashes are the CPU reference's
// (ref::hash), which the GPU equals bit for bit (tests/gpu/gpu_test.cpp).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "variant/variant.h"

namespace noisegen::analyze {

// The leading binary digits of v / M that a hash of range M fills:
// floor(log2 M), at most 32 (perm 8, mod61 5, mod289 8, pcg 32).
int hashDigits(Hash hash);

// Those digits of a hash value as an integer: for perm its low bits (the
// table index Perlin's convention reads, docs/variants.md), for every other
// hash floor(v * 2^digits / M).
std::uint32_t leadingDigits(Hash hash, std::uint32_t v, int digits);

struct HashQualityOptions {
  int dim = 3;
  std::uint32_t seed = 0;
  int avalancheSamples = 4096;  // random cells, each with every input bit flipped
  // Hashes without a period of at most 2^25 cells per box are measured over
  // 2^(boxBits / dim) cells per side.
  int boxBits = 24;
};

struct HashQuality {
  std::string hash;
  int dim = 3;
  std::uint64_t range = 0;
  int digits = 0;
  // Distinct values, digit bias and corner use are over [0, boxSide)^dim:
  // one period when that is at most 2^25 cells, else 2^(boxBits / dim) per side.
  int boxSide = 0;
  std::uint64_t cells = 0;
  std::uint64_t distinct = 0;
  std::vector<double> digitOnes;  // P(digit d is 1), d = 1 (leading) .. digits
  double maxDigitBias = 0;        // max |P - 0.5|
  // Flip one of the low 16 bits of one input coordinate: the mean fraction
  // of output digits that change (0.5 ideal), and the worst pair's
  // |P(change) - 0.5| over (input bit, output digit).
  double avalanche = 0;
  double maxAvalancheBias = 0;
  // Cells per corner gradient (index: the components' signs as binary
  // digits, 1 for -1, x most significant)
  // over the box, and over one row x = 0 .. boxSide - 1 (y = z = w = 0).
  std::vector<std::uint64_t> cornerUse;
  std::vector<std::uint64_t> cornerUseRow;
};

HashQuality hashQuality(Hash hash, const HashQualityOptions& options);

}  // namespace noisegen::analyze
