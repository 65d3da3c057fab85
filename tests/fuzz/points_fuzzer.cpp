// libFuzzer target for parsePoints (the point files of `noisegen eval`). The
// first byte picks the dimension (byte % 4 + 1); the rest is the file's text.
//
// Bad input must come back as a Result error naming the source. A crash, a
// sanitizer report or an exception escaping is a bug; so is an accepted point
// that is not finite, lies beyond the documented +-1e9 lattice units, or has
// components beyond its dimension; so is an error message with a control
// byte or one longer than a line should be.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

#include "io/points.h"

namespace {

void require(bool condition) {
  if (!condition) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const int dim = data[0] % 4 + 1;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data) + 1, size - 1));
  const auto points = noisegen::io::parsePoints(in, dim, "fuzz.txt");
  if (!points) {
    const std::string& message = points.error().message;
    require(message.rfind("fuzz.txt", 0) == 0);
    require(message.size() < 400);
    for (char c : message) require(static_cast<unsigned char>(c) >= 0x20 && c != 0x7f);
    return 0;
  }
  for (const auto& point : *points) {
    for (int i = 0; i < 4; ++i) {
      require(std::isfinite(point[i]));
      require(std::abs(point[i]) <= 1e9);
      if (i >= dim) require(point[i] == 0.0);
    }
  }
  return 0;
}
