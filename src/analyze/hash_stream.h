// A hash's output stream over lattice coordinates, for test batteries such
// as dieharder (bench/hash_battery.sh): cells in the order a render consumes
// them (x fastest, then y, z, w; rows kHashStreamSide cells long, the last
// axis unbounded), each contributing its hashDigits() leading digits
// (analyze/hash_quality.h), packed most significant first into 32-bit words.
#pragma once

#include <cstdint>

#include <glm/vec4.hpp>

#include "variant/variant.h"

namespace noisegen::analyze {

inline constexpr int kHashStreamSide = 1024;

class HashStream {
 public:
  HashStream(Hash hash, int dim, std::uint32_t seed);

  std::uint32_t next();
  int digits() const { return digits_; }

 private:
  std::uint32_t nextDigits();

  Variant variant_;
  int digits_;
  glm::ivec4 cell_{0};
  std::uint64_t buffer_ = 0;  // pending digits, in the low `pending_` bits
  int pending_ = 0;
};

}  // namespace noisegen::analyze
