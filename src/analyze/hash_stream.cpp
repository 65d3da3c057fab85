#include "analyze/hash_stream.h"

#include "analyze/hash_quality.h"
#include "ref/reference.h"

namespace noisegen::analyze {

HashStream::HashStream(Hash hash, int dim, std::uint32_t seed) : digits_(hashDigits(hash)) {
  variant_.dim = dim;
  variant_.gradient = Gradient::corner;
  variant_.hash = hash;
  variant_.seed = seed;
}

std::uint32_t HashStream::nextDigits() {
  const std::uint32_t digits = leadingDigits(variant_.hash, ref::hash(variant_, cell_), digits_);
  // Advance like a render: x fastest; every axis but the last wraps.
  for (int axis = 0; axis < variant_.dim; ++axis) {
    if (axis == variant_.dim - 1 || ++cell_[axis] < kHashStreamSide) {
      if (axis == variant_.dim - 1) ++cell_[axis];
      break;
    }
    cell_[axis] = 0;
  }
  return digits;
}

std::uint32_t HashStream::next() {
  while (pending_ < 32) {
    buffer_ = (buffer_ << digits_) | nextDigits();
    pending_ += digits_;
  }
  pending_ -= 32;
  const auto word = static_cast<std::uint32_t>(buffer_ >> pending_);
  buffer_ &= (std::uint64_t{1} << pending_) - 1;
  return word;
}

}  // namespace noisegen::analyze
