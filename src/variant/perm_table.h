// Perlin's 256-entry permutation (Perlin 2002), the data the GPU reads for
// the `perm` hash. The CPU reference keeps its own copy, typed separately,
// and the tests compare the two implementations.
#pragma once

#include <array>
#include <cstdint>

namespace noisegen {

const std::array<std::uint32_t, 256>& perlinPermutation();

}  // namespace noisegen
