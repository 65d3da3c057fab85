// Integer cell arithmetic the CPU references share: the GPU's wrapping
// 32-bit adds, and the non-negative remainder GLSL's templates compute for
// periods (C++'s % keeps the sign of the dividend).
#pragma once

#include <cstdint>

namespace noisegen::ref {

inline std::uint32_t asUnsigned(int value) { return static_cast<std::uint32_t>(value); }

inline int wrappingAdd(int a, int b) { return static_cast<int>(asUnsigned(a) + asUnsigned(b)); }

inline int nonNegativeMod(int value, int modulus) {
  const int remainder = value % modulus;
  return remainder < 0 ? remainder + modulus : remainder;
}

}  // namespace noisegen::ref
